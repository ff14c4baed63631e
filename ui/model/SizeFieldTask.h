#pragma once
/// \file SizeFieldTask.h
/// The size field the studio shows (the view's colouring by h, the Size panel's statistics), built off the
/// GUI thread: its background grid has up to about a million nodes. A request carries a copy, taken on the
/// GUI thread, of what the field is built from: the size settings' parts and the domain's curves as point
/// lists (a mesh's curves, or an input's before it is triangulated). The worker triangulates the curves
/// alone (pipeline::triangulateInput, which checks them first) and builds the field over that domain
/// (buildSizeField): the same points, so the same field as over the document's domain. The newest request
/// wins and a clear drops the build under way (model/BackgroundTask.h, whose worker's generations are the
/// one guard: a result is delivered only when no newer request or clear came after it), so a field of
/// older parts or curves never lands. A request whose key is the field's or the one under way starts
/// nothing.

#include <QObject>
#include <QString>
#include <memory>
#include <string>
#include <vector>

#include "geometry/Point.h"
#include "size/GradedSizeField.h"
#include "size/SizeSpec.h"

namespace harley::ui {

class BackgroundTask;

class SizeFieldTask : public QObject {
  Q_OBJECT
 public:
  /// What a field is built from, copied on the GUI thread.
  struct Input {
    SizeSpec spec;
    /// Each curve's points in order (the last the outer boundary), as the domain or the input has them.
    std::vector<std::vector<Point2>> curves;
  };

  explicit SizeFieldTask(QObject* parent = nullptr);
  ~SizeFieldTask() override;

  /// Builds the field of `input` on the worker, unless `key` (what the input is: the parts' text and the
  /// curves' origin) is the field's or the request's under way. field() is null until it is ready.
  void request(Input input, const std::string& key);
  /// No field wanted (no parts, no curves): a build under way is dropped; field() is null and note() says
  /// `why`.
  void clear(const QString& why);

  /// The newest request's field: null while it is being built, or when it could not be (note() says why).
  const std::shared_ptr<const GradedSizeField>& field() const { return field_; }
  /// What the field is ("h from 0.02 to 0.5 (grading 1.2)"), why there is none, or that it is being built.
  const QString& note() const { return note_; }
  /// True while a requested field is being built.
  bool isBusy() const;
  /// Blocks, handling events, until the newest request's field is delivered (tests, batch screenshots).
  void waitForField();
  /// Blocks without running the event loop until the newest request's field is delivered.
  void deliverNow();

 signals:
  /// field() and note() are the newest request's (a field built, or why none was).
  void ready();

 private:
  BackgroundTask* task_;
  std::shared_ptr<const GradedSizeField> field_;
  QString note_;
  std::string key_;  ///< the newest request's
};

}  // namespace harley::ui

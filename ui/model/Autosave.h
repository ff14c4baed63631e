#pragma once
/// \file Autosave.h
/// Session safety: while the document has unexported changes, Autosave writes it every few minutes to a
/// recovery folder of its own under QStandardPaths::AppDataLocation ("recovery/<session>/"), through the
/// engine's writers: the mesh and its curves as a HARLEY grid file (its markers in the sidecar beside it,
/// io/MarkerFile.h, when they are named) with each cell's corners beside it (so
/// the cells come back starting where they did: model/CellCorners.h), the solution (if any) as a REAL*8
/// solution file in the grid's order, and a small JSON manifest naming them. The manifest is written last
/// and atomically (QSaveFile), and names files of its own generation, so a recovery folder holds either
/// the previous complete save or the new one, never half of one. The writing runs on a thread of its own
/// (model/Worker.h: QtConcurrent::run, low priority), so the window never waits for it; it writes its own
/// copy of the document (Document::copy), taken when the save starts. The manifest also holds the operations'
/// settings (keepSettings), so a restored session goes on with the choices it had.
///
/// The folder is removed when the document becomes clean (exported, or undone to where it was exported)
/// and when the session ends cleanly (endSession). A lock file in the folder is held while the session
/// lives: a folder whose lock is free (its process ended without endSession, or crashed) is a session
/// that did not end cleanly, and findRecoveries offers it to the next start (RecoveryPrompt.h).

#include <QDateTime>
#include <QJsonObject>
#include <QObject>
#include <QString>
#include <QTimer>
#include <chrono>
#include <memory>
#include <optional>
#include <vector>

#include "model/Document.h"
#include "model/Worker.h"

class QLockFile;

namespace harley::ui {

class OperationSettings;

/// A recovery left by a session that did not end cleanly.
struct RecoveryInfo {
  QString folder;        ///< the session's recovery folder
  QString manifest;      ///< its manifest file
  QString documentPath;  ///< the file the document was opened from (empty when there was none)
  QDateTime savedAt;     ///< when it was written (local time)
  std::size_t cells = 0;
  bool hasSolution = false;
};

/// What reading a recovery gives: the document's mesh, curves and solution, or why it cannot be read.
struct RecoveryRead {
  std::optional<DocumentCopy> snapshot;
  QString documentPath;
  /// The operations' settings when it was written (OperationSettings::toJson); empty when it has none.
  QJsonObject settings;
  QString error;  ///< the reader's message (file and line, or what is wrong); empty on success
};

class Autosave : public QObject {
  Q_OBJECT
 public:
  /// Starts this session's recovery folder under `root` (recoveryRoot() when empty) and takes its lock.
  /// Nothing is written before the document changes and the interval (0 = off, the default) passes.
  explicit Autosave(Document* document, const QString& root = {}, QObject* parent = nullptr);
  /// Waits for a write in progress and releases the lock; the recovery (if any) stays, as for a session
  /// that did not end cleanly. A clean exit calls endSession() first.
  ~Autosave() override;

  /// QStandardPaths::AppDataLocation + "/recovery".
  static QString recoveryRoot();

  /// Writes `settings` into every recovery too (OperationSettings::toJson); a change of them is a change to
  /// write, as one of the document is. They must outlive this object.
  void keepSettings(const OperationSettings* settings);

  /// The time between autosaves; zero or negative turns the timer off (saveNow still works).
  void setInterval(std::chrono::milliseconds interval);
  std::chrono::milliseconds interval() const;

  /// Starts writing the document now if it has changes not yet written (none when it is clean, or when a
  /// write is already running: the timer tries again). Returns whether a write was started; written() or
  /// failed() follows.
  bool saveNow();
  /// Blocks until the write in progress (if any) has finished and been reported.
  void waitForWrite();
  /// This session's folder and the manifest a finished write leaves there.
  QString folder() const { return folder_; }
  QString manifestPath() const;
  /// A clean end: removes this session's recovery folder and releases the lock.
  void endSession();

  /// Recoveries of sessions under `root` that did not end cleanly, newest first. Folders of live sessions
  /// (their lock held) are left alone; abandoned folders without a manifest are removed.
  static std::vector<RecoveryInfo> findRecoveries(const QString& root = {});
  /// Reads a recovery back through the engine's readers (the grid as File > Open grid reads it, the
  /// solution on it).
  static RecoveryRead readRecovery(const RecoveryInfo& recovery);
  /// Deletes a recovery (manifest first, so a half-deleted folder is never offered).
  static void discardRecovery(const RecoveryInfo& recovery);

 signals:
  /// A write finished: `manifest` holds a complete recovery of the document as it was when it started.
  void written(const QString& manifest);
  /// A write failed (disk full, folder not writable): the message names the file.
  void failed(const QString& message);

 private:
  void onWriteFinished(const QString& error);
  void removeFiles();

  Document* document_;
  const OperationSettings* settings_ = nullptr;
  QString folder_;
  std::unique_ptr<QLockFile> lock_;
  QTimer timer_;
  Worker worker_{QThread::LowPriority};  ///< the write in progress
  int generation_ = 0;
  quint64 revision_ = 0;         ///< counts the document's changes
  quint64 writtenRevision_ = 0;  ///< the revision the recovery holds (0 = none)
  quint64 writingRevision_ = 0;  ///< the revision being written
};

}  // namespace harley::ui

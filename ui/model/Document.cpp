#include "model/Document.h"

#include <QtGlobal>
#include <algorithm>
#include <stdexcept>

#include "edit/VertexAttribute.h"
#include "model/DeferredCopy.h"
#include "model/PartitionState.h"

namespace harley::ui {

Conserved combineConserved(std::span<const Conserved> values, std::span<const double> weights) {
  Conserved sum{0.0, 0.0, 0.0, 0.0};
  for (std::size_t k = 0; k < values.size(); ++k) {
    sum.rho += weights[k] * values[k].rho;
    sum.rhoU += weights[k] * values[k].rhoU;
    sum.rhoV += weights[k] * values[k].rhoV;
    sum.E += weights[k] * values[k].E;
  }
  return sum;
}

namespace {

DocumentView viewOf(const Domain& domain, const DocumentState& state) {
  DocumentView v;
  v.criterion = state.criterion;
  v.note = state.note;
  v.gridPointCount = state.gridPointCount;
  if (domain.mesh.triangleSlotCount() == 0) return v;
  v.domain = &domain;
  v.mesh = &domain.mesh;
  v.curves = domain.curves;
  v.solution = state.solution.get();
  v.partition = state.partition.get();
  return v;
}

}  // namespace

/// One announced change: aboutToChange() when made, and when it goes (the change's function returns or
/// throws) changeAbandoned() unless the change was installed meanwhile (every install counts a revision and
/// emits changed()). So every path of every change, a refusal or an exception included, ends its
/// announcement, and none can forget to.
class Document::ChangeAnnouncement {
 public:
  explicit ChangeAnnouncement(Document& document) : document_(document), revision_(document.revision_) {
    emit document_.aboutToChange();
  }
  ~ChangeAnnouncement() {
    if (document_.revision_ == revision_) emit document_.changeAbandoned();
  }
  ChangeAnnouncement(const ChangeAnnouncement&) = delete;
  ChangeAnnouncement& operator=(const ChangeAnnouncement&) = delete;

 private:
  Document& document_;
  const quint64 revision_;
};

DocumentView DocumentCopy::view() const { return viewOf(domain, state); }

DocumentCommand::DocumentCommand(Document* document, bool hasStep, DocumentState before, DocumentState after,
                                 const QString& text)
    : QUndoCommand(text),
      document_(document),
      hasStep_(hasStep),
      before_(std::move(before)),
      after_(std::move(after)) {}

void DocumentCommand::undo() { document_->undoCommand(*this); }

void DocumentCommand::redo() { document_->redoCommand(*this); }

Document::Document(QObject* parent) : QObject(parent), editor_(domain_) {
  // Connected first, so the copies are made before any other listener runs and before any write.
  connect(this, &Document::aboutToChange, this, &Document::makeDeferredCopies, Qt::DirectConnection);
}

Document::~Document() {
  // Whoever reads the domain off the GUI thread stops first (the view's scene build, the quality panel's
  // statistics: both may outlive the document by a moment, as a window's widgets do its members).
  emit aboutToChange();
  // The commands refer to this document: they go first.
  undoStack_.clear();
}

DocumentView Document::view() const { return viewOf(domain_, state_); }

DocumentCopy Document::copy() const {
  DocumentCopy c;
  c.domain = domain_;
  c.state = state_;
  // The worker's own values: the document's may change in place meanwhile.
  if (state_.solution) c.state.solution = std::make_shared<SolutionState>(*state_.solution);
  return c;
}

std::shared_ptr<DeferredCopy> Document::deferredCopy() const {
  std::erase_if(deferred_, [](const std::weak_ptr<DeferredCopy>& c) { return c.expired(); });
  auto copy = std::make_shared<DeferredCopy>(*this);
  deferred_.push_back(copy);
  return copy;
}

void Document::makeDeferredCopies() {
  // A copy dropped unread (its job never started) has expired; one a worker made already returns at once.
  for (const std::weak_ptr<DeferredCopy>& c : deferred_)
    if (const std::shared_ptr<DeferredCopy> copy = c.lock()) (void)copy->get();
  deferred_.clear();
}

void Document::clearHistory() {
  undoStack_.clear();
  history_.clear();
  undoStack_.setUndoLimit(undoLimit_);
  history_.setLimit(static_cast<std::size_t>(undoLimit_));
}

void Document::replaceInput(PointInput input, const QString& path, std::vector<Marker> markers) {
  const ChangeAnnouncement announced(*this);
  clearHistory();
  ++revision_;
  input_ = std::move(input);
  inputPath_ = path;
  editor_.detachAll();
  Domain empty;  // no mesh yet; the markers of the curves to come
  empty.markers = markersForCurves(std::move(markers), input_.curves.size());
  (void)editor_.replaceDomain(std::move(empty));  // through the editor, so it forgets the old mesh
  state_ = {};
  emit changed();
  emit replaced();
}

void Document::replaceWithMesh(DocumentCopy mesh, const QString& path) {
  const ChangeAnnouncement announced(*this);
  clearHistory();
  ++revision_;
  input_ = {};
  inputPath_ = path;
  editor_.detachAll();
  (void)editor_.replaceDomain(std::move(mesh.domain));
  state_ = std::move(mesh.state);
  state_.partition.reset();
  emit changed();
  emit replaced();
}

void Document::attachValues(bool forEdit) {
  editor_.detachAll();
  values_.reset();
  if (!forEdit || !state_.solution) return;
  values_ = std::make_unique<VectorAttribute<Conserved>>(state_.solution->values, combineConserved);
  editor_.attach(*values_);
}

void Document::install(DocumentState state, const EditChanges* changes) {
  ++revision_;
  state_ = std::move(state);
  editChanges_ = changes;
  emit changed();
  editChanges_ = nullptr;
}

void Document::commitDomain(DocumentCopy result, const QString& text) {
  const ChangeAnnouncement announced(*this);
  attachValues(false);  // the states keep their solutions whole
  EditResult r = editor_.replaceDomain(std::move(result.domain));
  history_.push(r.step);
  DocumentState after = std::move(result.state);
  after.partition.reset();  // it was of the cells before
  undoStack_.push(new DocumentCommand(this, true, state_, std::move(after), text));
}

std::size_t Document::markedCurveCount() const {
  return hasMesh() ? domain_.curves.size() : input_.curves.size();
}

void Document::setMarker(std::size_t curve, const Marker& marker, const QString& text) {
  const std::size_t curves = markedCurveCount();
  if (curve >= curves) throw std::out_of_range("no such curve");
  std::vector<Marker> markers = markersForCurves(domain_.markers, curves);
  markers[curve] = marker;
  const ChangeAnnouncement announced(*this);
  EditResult r = editor_.setMarkers(std::move(markers));  // a step of the markers alone
  history_.push(r.step);
  undoStack_.push(new DocumentCommand(this, true, state_, state_, text));
}

void Document::commitState(DocumentState after, const QString& text) {
  const ChangeAnnouncement announced(*this);  // the state's pointers change: readers off the GUI thread stop
  history_.discardRedo();                     // the undo stack drops the commands they belong to
  undoStack_.push(new DocumentCommand(this, false, state_, std::move(after), text));
}

EditResult Document::edit(const std::function<EditResult(DomainEditor&)>& run, const QString& text) {
  const ChangeAnnouncement announced(*this);
  attachValues(true);
  editor_.setCriterion(state_.criterion);
  EditResult result = run(editor_);
  if (result.ok() && result.step) pushEdit(result, text);
  return result;
}

EditResult Document::redoPrepared(EditResult prepared, const QString& text) {
  const ChangeAnnouncement announced(*this);
  attachValues(true);
  editor_.setCriterion(state_.criterion);
  prepared.changes = editor_.redo(*prepared.step).changes;  // std::logic_error: not this domain
  pushEdit(prepared, text);
  return prepared;
}

void Document::pushEdit(EditResult& result, const QString& text) {
  history_.push(result.step);
  DocumentState after = state_;
  after.gridPointCount = 0;  // the numbering is no longer the grid file's
  after.partition.reset();   // its parts are of the cells before the edit (undo brings them back)
  after.layers.reset();      // its cells and columns may be changed or renumbered (undo brings it back)
  after.note = QString::fromStdString(result.message);
  auto* command = new DocumentCommand(this, true, state_, std::move(after), text);
  // The push's redo installs the state with what the edit changed, so views update only that.
  pendingChanges_ = &result.changes;
  undoStack_.push(command);
  pendingChanges_ = nullptr;
}

void Document::undoCommand(DocumentCommand& command) {
  const ChangeAnnouncement announced(*this);
  if (!command.hasStep_) {
    install(command.before_, nullptr);
    return;
  }
  const EditStep* step = history_.nextUndo();
  if (!step) {
    qWarning("Document: an undo without a step in the history was ignored");
    return;
  }
  attachValues(step->kind() != EditKind::ReplaceDomain);
  editor_.setCriterion(command.after_.criterion);
  try {
    const EditResult r = history_.undo(editor_);
    install(command.before_, r.changes.wholeDomain ? nullptr : &r.changes);
  } catch (const std::logic_error& e) {
    qWarning("Document: %s", e.what());  // out of stack order: nothing was changed
  }
}

void Document::redoCommand(DocumentCommand& command) {
  if (command.made_) {
    // The push's redo: the change is made already; the document shows it now.
    command.made_ = false;
    const EditChanges* changes = pendingChanges_;
    install(command.after_, changes && !changes->wholeDomain ? changes : nullptr);
    return;
  }
  const ChangeAnnouncement announced(*this);
  if (!command.hasStep_) {
    install(command.after_, nullptr);
    return;
  }
  const EditStep* step = history_.nextRedo();
  if (!step) {
    qWarning("Document: a redo without a step in the history was ignored");
    return;
  }
  attachValues(step->kind() != EditKind::ReplaceDomain);
  editor_.setCriterion(command.before_.criterion);
  try {
    const EditResult r = history_.redo(editor_);
    install(command.after_, r.changes.wholeDomain ? nullptr : &r.changes);
  } catch (const std::logic_error& e) {
    qWarning("Document: %s", e.what());
  }
}

void Document::setUndoLimit(int limit) {
  undoLimit_ = std::max(0, limit);
  if (undoStack_.count() == 0) {
    undoStack_.setUndoLimit(undoLimit_);
    history_.setLimit(static_cast<std::size_t>(undoLimit_));
  }
}

}  // namespace harley::ui

#include "model/Autosave.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLockFile>
#include <QSaveFile>
#include <QStandardPaths>
#include <QUuid>
#include <algorithm>

#include "io/GridFile.h"
#include "io/MarkerFile.h"
#include "io/SolutionFile.h"
#include "mesh/GridConversion.h"
#include "model/CellCorners.h"
#include "model/DeferredCopy.h"
#include "model/GridSnapshot.h"
#include "model/OperationSettings.h"
#include "pipeline/GridOutput.h"
#include "solution/Adaptation.h"
#include "util/Errors.h"

namespace harley::ui {

namespace {

constexpr auto kManifestName = "manifest.json";
constexpr auto kLockName = "session.lock";
constexpr auto kFormat = "harley-studio recovery";
constexpr int kFormatVersion = 1;

const char* criterionKey(SwapCriterion c) { return c == SwapCriterion::MaxMin ? "maxmin" : "minmax"; }

QJsonObject encodingJson(const SolutionEncoding& e) {
  return {{"kind", e.kind == SolutionEncoding::Kind::Ascii ? "ascii" : "binary"},
          {"realBytes", e.realBytes},
          {"bigEndian", e.bigEndian}};
}

SolutionEncoding encodingFromJson(const QJsonObject& o) {
  SolutionEncoding e;
  e.kind =
      o.value("kind").toString() == "ascii" ? SolutionEncoding::Kind::Ascii : SolutionEncoding::Kind::Binary;
  e.realBytes = o.value("realBytes").toInt(8) == 4 ? 4 : 8;
  e.bigEndian = o.value("bigEndian").toBool(false);
  return e;
}

// Writes `snapshot` into `folder` as generation `generation`: the grid, the solution in the grid's order
// (REAL*8, exact), then the manifest naming them; files of other generations are removed afterwards.
// Returns the error message, empty on success. Runs on the autosave thread: it touches only its arguments.
QString writeRecovery(const QString& folder, int generation, const DocumentCopy& copy,
                      const QString& documentPath, const QJsonObject& settings) {
  const DocumentView snapshot = copy.view();
  const QString stem = QStringLiteral("mesh-%1").arg(generation);
  const QString gridName = stem + ".grid";
  QString solutionName, cornersName, markersName;
  try {
    const pipeline::GridOutcome made = pipeline::gridOf(copy.domain);
    const Grid& grid = made.grid;
    const std::vector<VertexId>& meshVertexOfGridPoint = made.meshVertexOfGridPoint;
    writeGridFile(QDir(folder).filePath(gridName).toStdString(), grid);
    if (!allDefaultMarkers(made.markers)) {  // the grid keeps curve numbers; the names go beside it
      markersName = gridName + ".markers";   // the sidecar readGridSnapshot reads back
      writeMarkerFile(QDir(folder).filePath(markersName).toStdString(), made.markers);
    }
    if (!snapshot.curves.empty()) {  // where each cell starts, which the grid does not keep
      cornersName = stem + ".corners";
      const QString error = writeCellCorners(QDir(folder).filePath(cornersName),
                                             cellCornersAsGridPoints(*snapshot.mesh, meshVertexOfGridPoint));
      if (!error.isEmpty()) return error;
    }
    if (snapshot.solution && !snapshot.curves.empty()) {
      solutionName = stem + ".soln";
      const SolutionState& s = *snapshot.solution;
      SolutionEncoding exact;  // binary REAL*8: every value as it is
      writeSolutionFile(QDir(folder).filePath(solutionName).toStdString(),
                        solutionForGrid(s.header, s.values, meshVertexOfGridPoint), exact);
    }
  } catch (const OutputError& e) {
    return QString::fromStdString(e.what());
  } catch (const GeometryError& e) {
    return QString::fromStdString(e.what());
  }

  QJsonObject manifest{{"format", kFormat},
                       {"version", kFormatVersion},
                       {"saved", QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs)},
                       {"document", documentPath},
                       {"grid", gridName},
                       {"criterion", criterionKey(snapshot.criterion)},
                       {"cells", qint64(snapshot.mesh->cellCount())}};
  if (!cornersName.isEmpty()) manifest["corners"] = cornersName;
  if (!markersName.isEmpty()) manifest["markers"] = markersName;
  if (!settings.isEmpty()) manifest["settings"] = settings;
  if (!solutionName.isEmpty()) {
    const SolutionState& s = *snapshot.solution;
    manifest["solution"] = QJsonObject{{"file", solutionName},
                                       {"encoding", encodingJson(s.header.encoding)},
                                       {"gamma", s.gamma},
                                       {"path", s.path},
                                       {"cycle", s.cycle},
                                       {"cycleCellsBefore", qint64(s.cycleCellsBefore)},
                                       {"cycleMaxCells", qint64(s.cycleMaxCells)}};
  }
  const QString manifestPath = QDir(folder).filePath(kManifestName);
  QSaveFile file(manifestPath);
  if (!file.open(QIODevice::WriteOnly) || file.write(QJsonDocument(manifest).toJson()) < 0 || !file.commit())
    return QStringLiteral("%1: cannot write (%2)").arg(manifestPath, file.errorString());

  // The manifest names this generation only: the files of earlier ones can go.
  const QDir dir(folder);
  for (const QString& name : dir.entryList({"mesh-*"}, QDir::Files))
    if (!name.startsWith(stem + ".")) QFile::remove(dir.filePath(name));
  return {};
}

std::optional<QJsonObject> readManifest(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return std::nullopt;
  const QJsonDocument json = QJsonDocument::fromJson(file.readAll());
  if (!json.isObject() || json.object().value("format").toString() != kFormat) return std::nullopt;
  return json.object();
}

}  // namespace

Autosave::Autosave(Document* document, const QString& root, QObject* parent)
    : QObject(parent), document_(document) {
  const QString base = root.isEmpty() ? recoveryRoot() : root;
  folder_ = QDir(base).filePath(QStringLiteral("session-%1").arg(QUuid::createUuid().toString(QUuid::Id128)));
  QDir().mkpath(folder_);
  lock_ = std::make_unique<QLockFile>(QDir(folder_).filePath(kLockName));
  lock_->setStaleLockTime(0);
  lock_->tryLock(0);  // a fresh folder of its own: nobody else holds it

  connect(document_, &Document::changed, this, [this] { ++revision_; });
  // Exported (or undone to the exported state): nothing left to recover.
  connect(document_->undoStack(), &QUndoStack::cleanChanged, this, [this](bool clean) {
    if (clean && !worker_.isRunning()) removeFiles();
  });
  connect(&timer_, &QTimer::timeout, this, [this] { saveNow(); });
}

void Autosave::keepSettings(const OperationSettings* settings) {
  if (settings_) disconnect(settings_, nullptr, this, nullptr);
  settings_ = settings;
  if (settings_) connect(settings_, &OperationSettings::changed, this, [this] { ++revision_; });
}

Autosave::~Autosave() {
  // The document may be gone already: only the write is waited for.
  worker_.drop();
}

QString Autosave::recoveryRoot() {
  return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).filePath("recovery");
}

void Autosave::setInterval(std::chrono::milliseconds interval) {
  if (interval.count() <= 0) {
    timer_.stop();
    return;
  }
  timer_.start(interval);
}

std::chrono::milliseconds Autosave::interval() const {
  return timer_.isActive() ? timer_.intervalAsDuration() : std::chrono::milliseconds(0);
}

QString Autosave::manifestPath() const { return QDir(folder_).filePath(kManifestName); }

bool Autosave::saveNow() {
  if (worker_.isRunning() || !lock_) return false;
  if (!document_->hasMesh() || !document_->isModified()) {
    removeFiles();
    return false;
  }
  if (writtenRevision_ == revision_ && QFileInfo::exists(manifestPath())) return false;
  // The writer reads its own copy of the document as it is now, made by the writer: the document goes on
  // meanwhile.
  const auto snapshot = document_->deferredCopy();
  const QString folder = folder_;
  // Absolute: the next start may run in another folder.
  const QString documentPath =
      document_->inputPath().isEmpty() ? QString() : QFileInfo(document_->inputPath()).absoluteFilePath();
  const QJsonObject settings = settings_ ? settings_->toJson() : QJsonObject();
  const int generation = ++generation_;
  writingRevision_ = revision_;
  // A write reported by waitForWrite already is not reported again when its queued end arrives (the worker's
  // generations).
  return worker_.start(
      [folder, generation, snapshot, documentPath, settings] {
        return writeRecovery(folder, generation, snapshot->get(), documentPath, settings);
      },
      [this](const QString& error) { onWriteFinished(error); });
}

void Autosave::waitForWrite() { worker_.waitForEnd(); }

void Autosave::onWriteFinished(const QString& error) {
  if (!error.isEmpty()) {
    emit failed(error);
    return;
  }
  writtenRevision_ = writingRevision_;
  // Exported while the write ran: the recovery is not needed.
  if (!document_->isModified()) {
    removeFiles();
    return;
  }
  emit written(manifestPath());
}

void Autosave::removeFiles() {
  if (!lock_) return;
  QFile::remove(manifestPath());
  const QDir dir(folder_);
  for (const QString& name : dir.entryList({"mesh-*"}, QDir::Files)) QFile::remove(dir.filePath(name));
  writtenRevision_ = 0;
}

void Autosave::endSession() {
  timer_.stop();
  waitForWrite();
  if (!lock_) return;
  removeFiles();
  lock_.reset();  // unlocks and removes the lock file
  QDir(folder_).removeRecursively();
}

std::vector<RecoveryInfo> Autosave::findRecoveries(const QString& root) {
  const QDir base(root.isEmpty() ? recoveryRoot() : root);
  std::vector<RecoveryInfo> found;
  for (const QString& name : base.entryList({"session-*"}, QDir::Dirs | QDir::NoDotAndDotDot)) {
    const QString folder = base.filePath(name);
    QLockFile lock(QDir(folder).filePath(kLockName));
    lock.setStaleLockTime(0);  // stale only when its process is gone, however old
    // Held: a live session's. A lock left by a process that is gone (a crash) is taken over.
    if (!lock.tryLock(0)) continue;
    RecoveryInfo info;
    info.folder = folder;
    info.manifest = QDir(folder).filePath(kManifestName);
    const std::optional<QJsonObject> manifest = readManifest(info.manifest);
    lock.unlock();
    if (!manifest) {
      QDir(folder).removeRecursively();  // a session that ended before anything was worth recovering
      continue;
    }
    info.documentPath = manifest->value("document").toString();
    info.savedAt =
        QDateTime::fromString(manifest->value("saved").toString(), Qt::ISODateWithMs).toLocalTime();
    info.cells = std::size_t(manifest->value("cells").toInteger());
    info.hasSolution = manifest->contains("solution");
    found.push_back(info);
  }
  std::sort(found.begin(), found.end(),
            [](const RecoveryInfo& a, const RecoveryInfo& b) { return a.savedAt > b.savedAt; });
  return found;
}

RecoveryRead Autosave::readRecovery(const RecoveryInfo& recovery) {
  RecoveryRead read;
  const std::optional<QJsonObject> manifest = readManifest(recovery.manifest);
  if (!manifest) {
    read.error = QStringLiteral("%1: not a recovery manifest").arg(recovery.manifest);
    return read;
  }
  const QDir dir(recovery.folder);
  try {
    DocumentCopy snapshot = readGridSnapshot(dir.filePath(manifest->value("grid").toString()).toStdString());
    if (manifest->contains("corners"))  // each cell starting where it did
      turnCellsToCorners(snapshot.domain.mesh,
                         readCellCorners(dir.filePath(manifest->value("corners").toString())));
    snapshot.state.criterion =
        manifest->value("criterion").toString() == "minmax" ? SwapCriterion::MinMax : SwapCriterion::MaxMin;
    if (manifest->contains("solution")) {
      const QJsonObject s = manifest->value("solution").toObject();
      auto state = readSolutionFor(snapshot.view(), dir.filePath(s.value("file").toString()).toStdString());
      state->header.encoding = encodingFromJson(s.value("encoding").toObject());
      state->gamma = s.value("gamma").toDouble(kDefaultGamma);
      state->path = s.value("path").toString();
      state->cycle = s.value("cycle").toInt();
      state->cycleCellsBefore = std::size_t(s.value("cycleCellsBefore").toInteger());
      state->cycleMaxCells = std::size_t(s.value("cycleMaxCells").toInteger());
      snapshot.state.solution = std::move(state);
    }
    // The restored mesh is a new one, as every operation's result: no longer a grid as read.
    snapshot.state.gridPointCount = 0;
    snapshot.state.note = QObject::tr("restored from the autosave of %1")
                              .arg(recovery.savedAt.toString(QLocale().dateTimeFormat(QLocale::ShortFormat)));
    read.snapshot = std::move(snapshot);
  } catch (const InputError& e) {
    read.error = QString::fromStdString(e.what());
  } catch (const GeometryError& e) {
    read.error = QString::fromStdString(e.what());
  }
  read.documentPath = manifest->value("document").toString();
  read.settings = manifest->value("settings").toObject();
  return read;
}

void Autosave::discardRecovery(const RecoveryInfo& recovery) {
  QFile::remove(recovery.manifest);
  QDir(recovery.folder).removeRecursively();
}

}  // namespace harley::ui

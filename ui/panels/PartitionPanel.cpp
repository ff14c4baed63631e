#include "panels/PartitionPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QStringList>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

#include "panels/JobProgress.h"

namespace harley::ui {

namespace {

QString numbers(const std::vector<std::uint32_t>& values) {
  QStringList out;
  for (const std::uint32_t v : values) out << QString::number(v);
  return out.join(' ');
}

}  // namespace

QString partitionSummary(const PartitionState& s) {
  return QObject::tr(
             "%1 parts, cut %2 edges, largest part %3 cells (imbalance %4), %5 exchanges in %6 cycles")
      .arg(s.result.partCount)
      .arg(s.result.cut)
      .arg(s.result.largestPartCells)
      .arg(s.result.imbalance, 0, 'f', 4)
      .arg(s.communication.exchanges.size())
      .arg(s.communication.cycleCount);
}

PartitionPanel::PartitionPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  addRequestForm(layout);
  addRunControls(layout);
  addPartTable(layout);
  addTotals(layout);
  addCostWeights(layout);
  addViewControls(layout);
  message_ = new QLabel;
  message_->setWordWrap(true);
  layout->addWidget(message_);
  layout->addStretch();

  connectControls();
  updateMethodChoices();
  showPartition(nullptr);
  setRunning(false);
}

// The request: dimension, method, balance, cut refinement.
void PartitionPanel::addRequestForm(QVBoxLayout* layout) {
  auto* form = new QFormLayout;
  dimension_ = new QSpinBox;
  dimension_->setObjectName("partitionDimension");
  dimension_->setRange(0, kMaxPartitionDimension);
  dimension_->setValue(2);
  dimension_->setToolTip(
      tr("The manual's \"dimension of coloring\": the mesh is split into 2^dimension parts"));
  method_ = new QComboBox;
  method_->setObjectName("partitionType");
  for (const PartitionMethod m : {PartitionMethod::CoordinateBisection, PartitionMethod::CuthillMcKee,
                                  PartitionMethod::Spectral, PartitionMethod::Metis})
    method_->addItem(QStringLiteral("%1 : %2").arg(int(m)).arg(partitionMethodTitle(m)), int(m));
  method_->setToolTip(
      tr("Recursive bisection by centroid coordinates (x and y alternating), by the Cuthill-McKee ordering, "
         "by the Fiedler vector of the graph Laplacian (spectral), or METIS"));
  balance_ = new QComboBox;
  balance_->setObjectName("partitionBalance");
  balance_->addItem(tr("Cells"), int(PartitionBalance::Cells));
  balance_->addItem(tr("Edges"), int(PartitionBalance::Edges));
  balance_->setToolTip(
      tr("Balance the parts' cell counts, or their edges (each edge shared by the cells beside it: the "
         "load of an edge-based solver)"));
  refineCut_ = new QCheckBox(tr("Refine the cut"));
  refineCut_->setObjectName("refineCut");
  refineCut_->setToolTip(
      tr("Fiduccia-Mattheyses refinement of the cut after every bisection, keeping the balance (types 1 "
         "to 3; METIS refines its own)"));
  axis_ = new QComboBox;
  axis_->setObjectName("coordinateAxis");
  axis_->addItem(tr("Alternate x and y"), int(CoordinateAxis::Alternate));
  axis_->addItem(tr("Across the longer side"), int(CoordinateAxis::LongerExtent));
  axis_->setToolTip(
      tr("Coordinate bisection: x and y in turn by level (the manual's rule), or across the longer side of "
         "each sub-mesh's bounding box (harley --coordinate-axis alternate|longer)"));
  cmSplit_ = new QComboBox;
  cmSplit_->setObjectName("cmSplit");
  cmSplit_->addItem(tr("Median"), int(CuthillMcKeeSplit::Median));
  cmSplit_->addItem(tr("Level-set boundary"), int(CuthillMcKeeSplit::LevelSet));
  cmSplit_->setToolTip(
      tr("Cuthill-McKee: split the ordering at its weighted median (balanced), or at the level-set boundary "
         "nearest it (fewer disconnected parts; harley --cm-split median|level-set)"));
  metisScheme_ = new QComboBox;
  metisScheme_->setObjectName("metisScheme");
  metisScheme_->addItem(tr("Recursive bisection"), int(MetisScheme::RecursiveBisection));
  metisScheme_->addItem(tr("k-way"), int(MetisScheme::KWay));
  metisScheme_->setToolTip(
      tr("METIS: recursive bisection or its k-way partitioning (harley --metis-scheme recursive|kway)"));
  spectralSolver_ = new QComboBox;
  spectralSolver_->setObjectName("spectralSolver");
  spectralSolver_->addItem(tr("Multilevel"), int(SpectralSolver::Multilevel));
  spectralSolver_->addItem(tr("Exact"), int(SpectralSolver::Exact));
  spectralSolver_->setToolTip(
      tr("Spectral: each Fiedler vector by the multilevel solve (coarsened, refined level by level; its "
         "lambda_2 is the vector's Rayleigh quotient) or the exact shift-invert solve (harley --spectral "
         "multilevel|exact)"));
  form->addRow(tr("Dimension"), dimension_);
  form->addRow(tr("Type"), method_);
  form->addRow(tr("Balance"), balance_);
  form->addRow(refineCut_);
  form->addRow(tr("Axis"), axis_);
  form->addRow(tr("CM split"), cmSplit_);
  form->addRow(tr("METIS"), metisScheme_);
  form->addRow(tr("Spectral"), spectralSolver_);
  layout->addLayout(form);
}

// Partition and Cancel, and the job's progress.
void PartitionPanel::addRunControls(QVBoxLayout* layout) {
  auto* buttons = new QHBoxLayout;
  run_ = new QPushButton(tr("Partition"));
  run_->setObjectName("partitionRun");
  run_->setToolTip(tr("Split the current mesh's cells into 2^dimension parts (one undo step)"));
  cancel_ = new QPushButton(tr("Cancel"));
  cancel_->setObjectName("partitionCancel");
  cancel_->setToolTip(tr("Stop the running operation; the document keeps the parts it had"));
  buttons->addWidget(run_);
  buttons->addWidget(cancel_);
  layout->addLayout(buttons);
  progress_ = new JobProgress;
  progress_->setToolTip(tr("The partitioning's progress: cells placed at the current level"));
  layout->addWidget(progress_);
}

// The per-part rows.
void PartitionPanel::addPartTable(QVBoxLayout* layout) {
  table_ = new QTableWidget(0, 5);
  table_->setObjectName("partitionTable");
  table_->setHorizontalHeaderLabels(
      {tr("Part"), tr("Cells"), tr("Interface vertices"), tr("Neighbours"), tr("Message lengths")});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setMinimumHeight(120);
  table_->setToolTip(
      tr("Per part: its cells, its vertices shared with other parts, the parts it exchanges with and the "
         "message length (shared vertices) to each, in the same order. Click a row (or a cell of the part "
         "in the view) to highlight the part: the other parts are dimmed"));
  layout->addWidget(table_);
}

// The partition's totals: cut, imbalance, maximum degree, colours, cost.
void PartitionPanel::addTotals(QVBoxLayout* layout) {
  auto* totals = new QGridLayout;
  const auto total = [&](const char* name, const QString& label, const QString& tip, int row, int column) {
    auto* value = new QLabel(QStringLiteral("-"));
    value->setObjectName(name);
    value->setToolTip(tip);
    auto* title = new QLabel(label);
    title->setToolTip(tip);
    totals->addWidget(title, row, column);
    totals->addWidget(value, row, column + 1);
    return value;
  };
  cut_ = total("partitionCut", tr("Cut"), tr("Interior edges between cells of different parts"), 0, 0);
  imbalance_ = total("partitionImbalance", tr("Imbalance"),
                     tr("The heaviest part's load over the average load (1 = perfect)"), 0, 2);
  maxDegree_ =
      total("partitionMaxDegree", tr("Max degree"),
            tr("The most parts one part exchanges with (the communication graph's maximum degree)"), 1, 0);
  colours_ =
      total("partitionColours", tr("Colours"),
            tr("Communication cycles: colours of the exchanges, no part twice in one (at most max degree "
               "+ 1)"),
            1, 2);
  cost_ = total("partitionCost", tr("Cost"),
                tr("sum over the cycles of alpha + beta m, m the cycle's longest message"), 2, 0);
  layout->addLayout(totals);
}

// The message cost's alpha and beta.
void PartitionPanel::addCostWeights(QVBoxLayout* layout) {
  auto* costRow = new QHBoxLayout;
  alpha_ = new QDoubleSpinBox;
  alpha_->setObjectName("messageAlpha");
  alpha_->setRange(0.0, 1e9);
  alpha_->setDecimals(4);
  alpha_->setValue(1.0);
  alpha_->setToolTip(tr("alpha: the start-up cost of a message"));
  beta_ = new QDoubleSpinBox;
  beta_->setObjectName("messageBeta");
  beta_->setRange(0.0, 1e9);
  beta_->setDecimals(4);
  beta_->setValue(0.01);
  beta_->setToolTip(tr("beta: the cost per shared vertex sent"));
  costRow->addWidget(new QLabel(QStringLiteral("α")));
  costRow->addWidget(alpha_);
  costRow->addWidget(new QLabel(QStringLiteral("β")));
  costRow->addWidget(beta_);
  layout->addLayout(costRow);
}

// What the view shows: the Fiedler bisection, the boundaries and the graph, the colourings.
void PartitionPanel::addViewControls(QVBoxLayout* layout) {
  auto* viewForm = new QFormLayout;
  bisection_ = new QComboBox;
  bisection_->setObjectName("fiedlerBisection");
  bisection_->setToolTip(
      tr("The spectral bisection whose Fiedler vector the view shows (0 splits the whole mesh; k's halves "
         "are split by 2k+1 and 2k+2)"));
  viewForm->addRow(tr("Bisection"), bisection_);
  layout->addLayout(viewForm);
  auto* toggles = new QHBoxLayout;
  boundaries_ = new QCheckBox(tr("Part boundaries"));
  boundaries_->setObjectName("partBoundaries");
  boundaries_->setChecked(true);
  boundaries_->setToolTip(tr("Draw the edges between parts as thick lines"));
  communication_ = new QCheckBox(tr("Communication graph"));
  communication_->setObjectName("communicationGraph");
  communication_->setToolTip(
      tr("Join the centroids of parts that exchange data, each line coloured by its communication cycle"));
  toggles->addWidget(boundaries_);
  toggles->addWidget(communication_);
  layout->addLayout(toggles);
  auto* shows = new QHBoxLayout;
  showParts_ = new QPushButton(tr("Colour by part"));
  showParts_->setObjectName("showParts");
  showParts_->setToolTip(tr("Colour the cells by part, neighbouring parts in different colours"));
  showFiedler_ = new QPushButton(tr("Show Fiedler vector"));
  showFiedler_->setObjectName("showFiedler");
  showFiedler_->setToolTip(
      tr("Colour by the chosen bisection's Fiedler vector, with contour lines dashed below its median"));
  shows->addWidget(showParts_);
  shows->addWidget(showFiedler_);
  layout->addLayout(shows);
}

// The controls' signals to the panel's.
void PartitionPanel::connectControls() {
  connect(run_, &QPushButton::clicked, this, &PartitionPanel::runRequested);
  connect(cancel_, &QPushButton::clicked, this, &PartitionPanel::cancelRequested);
  connect(alpha_, &QDoubleSpinBox::valueChanged, this, &PartitionPanel::updateCost);
  connect(beta_, &QDoubleSpinBox::valueChanged, this, &PartitionPanel::updateCost);
  connect(bisection_, &QComboBox::currentIndexChanged, this,
          [this] { emit fiedlerBisectionChanged(fiedlerBisection()); });
  connect(boundaries_, &QCheckBox::toggled, this, &PartitionPanel::boundariesToggled);
  connect(communication_, &QCheckBox::toggled, this, &PartitionPanel::communicationToggled);
  connect(showParts_, &QPushButton::clicked, this, [this] { emit colourRequested(ColourBy::byPart()); });
  connect(showFiedler_, &QPushButton::clicked, this,
          [this] { emit colourRequested(ColourBy::byFiedler(fiedlerBisection())); });
  connect(method_, &QComboBox::currentIndexChanged, this, &PartitionPanel::updateMethodChoices);
  connect(dimension_, &QSpinBox::valueChanged, this, &PartitionPanel::edited);
  connect(method_, &QComboBox::currentIndexChanged, this, &PartitionPanel::edited);
  connect(balance_, &QComboBox::currentIndexChanged, this, &PartitionPanel::edited);
  connect(refineCut_, &QCheckBox::toggled, this, &PartitionPanel::edited);
  for (QComboBox* choice : {axis_, cmSplit_, metisScheme_, spectralSolver_})
    connect(choice, &QComboBox::currentIndexChanged, this, &PartitionPanel::edited);
  connect(table_, &QTableWidget::itemSelectionChanged, this, [this] { emit partSelected(selectedPart()); });
  connect(alpha_, &QDoubleSpinBox::valueChanged, this, &PartitionPanel::edited);
  connect(beta_, &QDoubleSpinBox::valueChanged, this, &PartitionPanel::edited);
}

PartitionRequest PartitionPanel::request() const {
  PartitionRequest r;
  r.dimension = dimension_->value();
  r.method = PartitionMethod(method_->currentData().toInt());
  r.balance = PartitionBalance(balance_->currentData().toInt());
  r.refineCut = refineCut_->isChecked();
  r.axis = CoordinateAxis(axis_->currentData().toInt());
  r.cuthillMcKeeSplit = CuthillMcKeeSplit(cmSplit_->currentData().toInt());
  r.metisScheme = MetisScheme(metisScheme_->currentData().toInt());
  r.spectralSolver = SpectralSolver(spectralSolver_->currentData().toInt());
  return r;
}

PartitionSettings PartitionPanel::settings() const {
  PartitionSettings s;
  s.setRequest(request());
  s.alpha = alpha();
  s.beta = beta();
  return s;
}

void PartitionPanel::showSettings(const PartitionSettings& s) {
  showing_ = true;
  dimension_->setValue(s.dimension);
  if (const int k = method_->findData(int(s.method)); k >= 0) method_->setCurrentIndex(k);
  if (const int k = balance_->findData(int(s.balance)); k >= 0) balance_->setCurrentIndex(k);
  refineCut_->setChecked(s.refineCut);
  if (const int k = axis_->findData(int(s.axis)); k >= 0) axis_->setCurrentIndex(k);
  if (const int k = cmSplit_->findData(int(s.cuthillMcKeeSplit)); k >= 0) cmSplit_->setCurrentIndex(k);
  if (const int k = metisScheme_->findData(int(s.metisScheme)); k >= 0) metisScheme_->setCurrentIndex(k);
  if (const int k = spectralSolver_->findData(int(s.spectralSolver)); k >= 0)
    spectralSolver_->setCurrentIndex(k);
  alpha_->setValue(s.alpha);
  beta_->setValue(s.beta);
  showing_ = false;
}

void PartitionPanel::edited() {
  if (!showing_) emit settingsEdited(settings());
}

double PartitionPanel::alpha() const { return alpha_->value(); }

double PartitionPanel::beta() const { return beta_->value(); }

void PartitionPanel::setAvailable(bool mesh) {
  available_ = mesh;
  updateButtons();
}

void PartitionPanel::setRunning(bool running) {
  running_ = running;
  updateButtons();
}

void PartitionPanel::updateButtons() {
  run_->setEnabled(!running_ && available_);
  cancel_->setEnabled(running_);
  showParts_->setEnabled(state_ != nullptr);
  showFiedler_->setEnabled(fiedlerBisection() >= 0);
}

// Each method's own choice is enabled with its method; the cut refinement is not METIS's.
void PartitionPanel::updateMethodChoices() {
  const PartitionMethod m = request().method;
  refineCut_->setEnabled(m != PartitionMethod::Metis);
  axis_->setEnabled(m == PartitionMethod::CoordinateBisection);
  cmSplit_->setEnabled(m == PartitionMethod::CuthillMcKee);
  metisScheme_->setEnabled(m == PartitionMethod::Metis);
  spectralSolver_->setEnabled(m == PartitionMethod::Spectral);
}

void PartitionPanel::setMessage(const QString& text) { message_->setText(text); }

QString PartitionPanel::message() const { return message_->text(); }

void PartitionPanel::showPartition(std::shared_ptr<const PartitionState> state) {
  if (state && state == state_) return;
  state_ = std::move(state);
  setMessage(state_ ? partitionSummary(*state_) : QString());
  const int chosen = fiedlerBisection();
  {
    const QSignalBlocker block(bisection_);
    bisection_->clear();
    table_->setRowCount(0);
    if (state_) {
      const PartitionResult& r = state_->result;
      table_->setRowCount(int(state_->rows.size()));
      for (std::size_t p = 0; p < state_->rows.size(); ++p) {
        const PartRow& row = state_->rows[p];
        const int k = int(p);
        table_->setItem(k, 0, new QTableWidgetItem(QString::number(p)));
        table_->setItem(k, 1, new QTableWidgetItem(QString::number(row.cells)));
        table_->setItem(k, 2, new QTableWidgetItem(QString::number(row.interfaceVertices)));
        table_->setItem(k, 3, new QTableWidgetItem(numbers(row.neighbours)));
        table_->setItem(k, 4, new QTableWidgetItem(numbers(row.messageLengths)));
      }
      for (const BisectionRecord& b : r.bisections)
        if (!b.fiedlerVector.empty())
          bisection_->addItem(tr("%1: level %2, %3 cells, λ2 = %4")
                                  .arg(b.node)
                                  .arg(b.level)
                                  .arg(b.cells)
                                  .arg(b.fiedlerValue, 0, 'g', 6),
                              int(b.node));
      if (const int k = bisection_->findData(chosen); k >= 0) bisection_->setCurrentIndex(k);
    }
  }
  if (state_) {
    const PartitionResult& r = state_->result;
    cut_->setText(QString::number(r.cut));
    imbalance_->setText(QString::number(r.imbalance, 'f', 4));
    maxDegree_->setText(QString::number(state_->communication.maxDegree));
    colours_->setText(QString::number(state_->communication.cycleCount));
  } else {
    for (QLabel* l : {cut_, imbalance_, maxDegree_, colours_}) l->setText(QStringLiteral("-"));
  }
  updateCost();
  updateButtons();
  if (fiedlerBisection() != chosen) emit fiedlerBisectionChanged(fiedlerBisection());
}

void PartitionPanel::updateCost() {
  if (!state_) {
    cost_->setText(QStringLiteral("-"));
    return;
  }
  const CommunicationCost cost = communicationCost(state_->communication, alpha(), beta());
  cost_->setText(QString::number(cost.total, 'g', 6));
}

int PartitionPanel::fiedlerBisection() const {
  return bisection_->count() > 0 ? bisection_->currentData().toInt() : -1;
}

void PartitionPanel::setFiedlerBisection(int node) {
  if (const int k = bisection_->findData(node); k >= 0) bisection_->setCurrentIndex(k);
}

int PartitionPanel::selectedPart() const {
  const QList<QTableWidgetItem*> items = table_->selectedItems();
  return state_ && !items.isEmpty() ? items.front()->row() : -1;
}

void PartitionPanel::selectPart(int part) {
  if (part < 0 || part >= table_->rowCount())
    table_->clearSelection();
  else
    table_->selectRow(part);
}

bool PartitionPanel::boundariesOn() const { return boundaries_->isChecked(); }

bool PartitionPanel::communicationOn() const { return communication_->isChecked(); }

}  // namespace harley::ui

#include "workbench/inspector_dock.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QFileDialog>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPixmap>
#include <QPushButton>
#include <QRadioButton>
#include <QResizeEvent>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>

namespace agrimap::workbench {
namespace {

QString number(const std::optional<double>& v, int decimals) {
  return v ? QString::number(*v, 'f', decimals) : QStringLiteral("–");
}

// A word-wrapped caption whose minimum height is what its text needs at its current width.
// QLabel's own minimum assumes a much wider line, so when the dock is short (the Inspector of
// a 1400x900 window) the layout gave the caption two lines of its four and clipped the rest.
class Caption : public QLabel {
 public:
  Caption() {
    setWordWrap(true);
    setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Minimum);
  }
  QSize minimumSizeHint() const override {
    QSize s = QLabel::minimumSizeHint();
    if (width() > 0) s.setHeight(std::max(s.height(), heightForWidth(width())));
    return s;
  }

 protected:
  void resizeEvent(QResizeEvent* e) override {
    QLabel::resizeEvent(e);
    // A new width can need another number of lines: ask the layout again.
    if (e->size().width() != e->oldSize().width()) updateGeometry();
  }
};

}  // namespace

InspectorDock::InspectorDock(QWidget* parent) : QDockWidget(tr("Inspector"), parent) {
  setObjectName("inspector_dock");
  auto* body = new QWidget;
  auto* layout = new QVBoxLayout(body);

  auto* sub_box = new QGroupBox(tr("Submaps"));
  auto* sub = new QVBoxLayout(sub_box);
  submaps_ = new QListWidget;
  submaps_->setToolTip(tr("The submaps the scans were matched against, in creation order"));
  alone_ = new QCheckBox(tr("Only this submap"));
  alone_->setToolTip(tr("Hide the map cloud and show the selected submap alone"));
  sub->addWidget(submaps_, 1);
  sub->addWidget(alone_);

  auto* ghost_box = new QGroupBox(tr("Ghosting"));
  auto* ghost = new QVBoxLayout(ghost_box);
  ghost_ = new QCheckBox(tr("Overlay the scan at the cursor on the map"));
  ghost_->setObjectName("ghosting");
  ghost_->setChecked(true);
  ghost_text_ = new Caption;
  ghost_text_->setObjectName("ghost_caption");
  ghost->addWidget(ghost_);
  ghost->addWidget(ghost_text_);

  auto* images_box = new QGroupBox(tr("Images of this frame"));
  auto* images_layout = new QVBoxLayout(images_box);
  images_ = new QWidget;
  images_->setObjectName("frame_images");
  new QGridLayout(images_);
  images_layout->addWidget(images_);

  auto* ab_box = new QGroupBox(tr("A/B comparison"));
  auto* ab = new QVBoxLayout(ab_box);
  auto* keep = new QHBoxLayout;
  keep_a_ = new QPushButton(tr("Keep as A"));
  keep_b_ = new QPushButton(tr("Keep as B"));
  keep_a_->setToolTip(tr("Keep the current run's trajectory and map as run A"));
  keep_b_->setToolTip(tr("Keep the current run's trajectory and map as run B"));
  keep->addWidget(keep_a_);
  keep->addWidget(keep_b_);
  auto* show = new QHBoxLayout;
  show->addWidget(new QLabel(tr("Show")));
  shown_ = new QButtonGroup(this);
  const std::pair<Shown, QString> choices[] = {
      {Shown::kLive, tr("Live")}, {Shown::kA, tr("A")}, {Shown::kB, tr("B")}};
  for (const auto& [id, text] : choices) {
    auto* b = new QRadioButton(text);
    shown_->addButton(b, static_cast<int>(id));
    show->addWidget(b);
  }
  shown_->button(static_cast<int>(Shown::kLive))->setChecked(true);
  show->addStretch(1);
  auto* ref = new QHBoxLayout;
  reference_ = new QLineEdit;
  reference_->setPlaceholderText(tr("Reference trajectory (TUM)"));
  reference_->setToolTip(tr("Ground truth for the pose errors, e.g. ground_truth.tum"));
  auto* browse = new QToolButton;
  browse->setText(tr("…"));
  ref->addWidget(reference_, 1);
  ref->addWidget(browse);
  table_ = new QTableWidget(0, 2);
  table_->setHorizontalHeaderLabels({tr("A"), tr("B")});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
  table_->setWordWrap(false);
  ab->addLayout(keep);
  ab->addLayout(show);
  ab->addLayout(ref);
  ab->addWidget(table_, 1);

  layout->addWidget(sub_box, 1);
  layout->addWidget(ghost_box);
  layout->addWidget(images_box);
  layout->addWidget(ab_box, 2);
  setWidget(body);

  connect(submaps_, &QListWidget::currentRowChanged, this, &InspectorDock::submap_changed);
  connect(alone_, &QCheckBox::toggled, this, &InspectorDock::submap_changed);
  connect(ghost_, &QCheckBox::toggled, this, &InspectorDock::ghosting_changed);
  connect(keep_a_, &QPushButton::clicked, this, [this] { emit keep_requested(false); });
  connect(keep_b_, &QPushButton::clicked, this, [this] { emit keep_requested(true); });
  connect(shown_, &QButtonGroup::idClicked, this,
          [this](int id) { emit shown_changed(static_cast<Shown>(id)); });
  connect(reference_, &QLineEdit::editingFinished, this,
          [this] { emit reference_changed(reference_->text()); });
  connect(browse, &QToolButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Reference trajectory"), reference_->text(), tr("TUM trajectories (*.tum *.txt)"));
    if (!path.isEmpty()) set_reference_path(path);
  });
  show_runs(nullptr, nullptr, nullptr, nullptr);
  set_frame_images({});
}

void InspectorDock::set_frame_images(const std::vector<FrameImage>& images) {
  auto* grid = static_cast<QGridLayout*>(images_->layout());
  while (QLayoutItem* item = grid->takeAt(0)) {
    delete item->widget();
    delete item;
  }
  if (images.empty()) {
    auto* none = new Caption;
    none->setText(tr("The pipeline made no images for this frame."));
    grid->addWidget(none, 0, 0);
    none->show();
    return;
  }
  constexpr int kColumns = 2;
  for (std::size_t k = 0; k < images.size(); ++k) {
    auto* picture = new QLabel;
    picture->setPixmap(QPixmap::fromImage(images[k].image));
    picture->setToolTip(images[k].caption);
    auto* caption = new Caption;
    caption->setText(images[k].caption);
    const int row = static_cast<int>(k / kColumns) * 2, col = static_cast<int>(k % kColumns);
    grid->addWidget(picture, row, col, Qt::AlignHCenter);
    grid->addWidget(caption, row + 1, col);
    picture->show();  // added to a visible dock: not shown by the layout on its own
    caption->show();
  }
}

void InspectorDock::set_submaps(const std::vector<SubmapView>& submaps) {
  const int keep = selected_submap();
  QSignalBlocker block(submaps_);
  submaps_->clear();
  for (const auto& s : submaps) {
    std::size_t occupied = 0;
    for (auto v : s.grid->data) occupied += v >= 50;
    auto* item = new QListWidgetItem(tr("Submap %1 · frames %2–%3 · %4 occupied cells")
                                         .arg(s.index)
                                         .arg(s.first_frame)
                                         .arg(s.last_frame)
                                         .arg(occupied),
                                     submaps_);
    item->setData(Qt::UserRole, s.index);
    if (s.index == keep) submaps_->setCurrentItem(item);
  }
  if (submaps.empty()) {
    auto* item = new QListWidgetItem(tr("No submaps: the pipeline outputs no grid per frame."));
    item->setFlags(Qt::NoItemFlags);
    submaps_->addItem(item);
  }
}

int InspectorDock::selected_submap() const {
  const QListWidgetItem* item = submaps_->currentItem();
  return item && item->data(Qt::UserRole).isValid() ? item->data(Qt::UserRole).toInt() : -1;
}

void InspectorDock::select_submap(int index) {
  for (int r = 0; r < submaps_->count(); ++r) {
    if (submaps_->item(r)->data(Qt::UserRole).toInt() == index) submaps_->setCurrentRow(r);
  }
}

bool InspectorDock::submap_alone() const { return alone_->isChecked(); }
bool InspectorDock::ghosting() const { return ghost_->isChecked(); }
void InspectorDock::set_ghost_text(const QString& text) { ghost_text_->setText(text); }

InspectorDock::Shown InspectorDock::shown() const {
  return static_cast<Shown>(shown_->checkedId());
}

void InspectorDock::set_shown(Shown s) {
  shown_->button(static_cast<int>(s))->setChecked(true);
  emit shown_changed(s);
}

QString InspectorDock::reference_path() const { return reference_->text(); }

void InspectorDock::set_reference_path(const QString& path) {
  reference_->setText(path);
  emit reference_changed(path);
}

void InspectorDock::show_runs(const KeptRun* a, const RunFigures* fa, const KeptRun* b,
                              const RunFigures* fb) {
  const QStringList rows = {tr("Pipeline"),
                            tr("Frames"),
                            tr("Poses"),
                            tr("Path length [m]"),
                            tr("APE RMSE [m]"),
                            tr("APE max [m]"),
                            tr("RPE RMSE [m/frame]"),
                            tr("RPE rotation [deg/frame]"),
                            tr("Note")};
  table_->setRowCount(static_cast<int>(rows.size()));
  table_->setVerticalHeaderLabels(rows);
  auto column = [this](int c, const KeptRun* run, const RunFigures* f) {
    QStringList v;
    if (!run || !f) {
      v = QStringList(9, QStringLiteral("–"));
      v[0] = tr("(not kept)");
    } else {
      v = {QString::fromStdString(run->label),
           QString::number(f->frames),
           QString::number(f->poses),
           number(f->path_length, 2),
           number(f->ape_rmse, 3),
           number(f->ape_max, 3),
           number(f->rpe_rmse, 4),
           number(f->rpe_rot_rmse, 3),
           QString::fromStdString(f->error)};
    }
    for (int r = 0; r < v.size(); ++r) {
      auto* item = new QTableWidgetItem(v[r]);
      item->setToolTip(v[r]);
      table_->setItem(r, c, item);
    }
  };
  column(0, a, fa);
  column(1, b, fb);
}

}  // namespace agrimap::workbench

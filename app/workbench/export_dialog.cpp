#include "workbench/export_dialog.h"

#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QDir>
#include <QEventLoop>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QTemporaryDir>
#include <QThread>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <filesystem>
#include <map>

#include "io/export.h"
#include "model/lane_graph.h"
#include "pipeline/exportable.h"
#include "run/run_export.h"

namespace agrimap::workbench {

namespace fs = std::filesystem;

namespace {
QString q(const std::string& s) { return QString::fromStdString(s); }

}  // namespace

// The formats core/io's export_product_files writes for each product type, with a label.
std::vector<ExportFormat> export_formats(const pipeline::Product& p) {
  static const std::map<std::string, const char*> labels = {
      {"pcd", QT_TRANSLATE_NOOP("agrimap::workbench::ExportDialog", "Point cloud (PCD)")},
      {"ply", QT_TRANSLATE_NOOP("agrimap::workbench::ExportDialog", "Point cloud (PLY)")},
      {"las", QT_TRANSLATE_NOOP("agrimap::workbench::ExportDialog", "Point cloud (LAS)")},
      {"bag", QT_TRANSLATE_NOOP("agrimap::workbench::ExportDialog", "ROS 1 bag")},
      {"pgm", QT_TRANSLATE_NOOP("agrimap::workbench::ExportDialog", "Nav2 map (PGM + YAML)")},
      {"tif", QT_TRANSLATE_NOOP("agrimap::workbench::ExportDialog", "GeoTIFF")},
      {"tum", QT_TRANSLATE_NOOP("agrimap::workbench::ExportDialog", "TUM trajectory")},
      {"csv", QT_TRANSLATE_NOOP("agrimap::workbench::ExportDialog", "CSV")},
      {"geojson", QT_TRANSLATE_NOOP("agrimap::workbench::ExportDialog", "GeoJSON line")}};
  const auto label = [](const char* text) {
    return QCoreApplication::translate("agrimap::workbench::ExportDialog", text);
  };
  if (p.get<pipeline::ExportablePtr>())
    return {
        {label(QT_TRANSLATE_NOOP("agrimap::workbench::ExportDialog", "The plugin's files")), {}}};
  const bool graph = p.get<LaneGraph>() != nullptr;  // its GeoJSON and CSV are other files
  std::vector<ExportFormat> out;
  for (const auto& f : io::export_formats(p)) {
    const char* text = labels.at(f.name);
    if (graph && f.name == "geojson") {
      text = QT_TRANSLATE_NOOP("agrimap::workbench::ExportDialog", "Nav2 route graph (GeoJSON)");
    }
    if (graph && f.name == "csv") {
      text = QT_TRANSLATE_NOOP("agrimap::workbench::ExportDialog", "Nodes and edges (CSV)");
    }
    QStringList suffixes;
    for (const auto& s : f.suffixes) suffixes << q(s);
    out.push_back({label(text), suffixes, f.name});
  }
  return out;
}

ExportSummary export_products(const pipeline::ProductMap& products,
                              const std::vector<ExportChoice>& choices, const QString& dir,
                              const io::ExportProvenance& provenance,
                              const std::atomic<bool>& cancel,
                              const std::function<void(int, int)>& progress) {
  ExportSummary out;
  if (!QDir().mkpath(dir)) {
    out.errors << QCoreApplication::translate("agrimap::workbench::ExportDialog",
                                              "%1: cannot create the folder")
                      .arg(dir);
    return out;
  }
  QTemporaryDir staging(QDir(dir).filePath(".agrimap-export-XXXXXX"));
  if (!staging.isValid()) {
    out.errors << QCoreApplication::translate("agrimap::workbench::ExportDialog",
                                              "%1: cannot write in the folder")
                      .arg(dir);
    return out;
  }
  int done = 0;
  for (const auto& choice : choices) {
    if (cancel) {
      out.cancelled = true;
      break;
    }
    const auto it = products.find(choice.product);
    Expected<std::vector<std::string>> files = Error{"product '" + choice.product + "' is gone"};
    if (it != products.end()) {
      std::vector<std::string> items;  // the chosen formats, as `agrimap-cli run --formats`
      for (const auto& f : choice.formats) {
        if (!f.name.empty()) items.push_back(choice.product + "." + f.name);
      }
      pipeline::Context ctx;
      files = run::export_product(it->second, choice.product, staging.path().toStdString(),
                                  provenance, ctx, items);
    }
    if (!files.ok()) {
      out.errors << q(files.error());
    } else {
      for (const auto& f : *files) {
        const fs::path from = fs::path(staging.path().toStdString()) / fs::path(f).filename();
        const fs::path to = fs::path(dir.toStdString()) / from.filename();
        std::error_code ec;
        fs::rename(from, to, ec);
        if (ec) {
          out.errors << QCoreApplication::translate("agrimap::workbench::ExportDialog",
                                                    "%1: cannot move into place (%2)")
                            .arg(q(to.string()), q(ec.message()));
        } else {
          out.written << q(to.string());
        }
      }
    }
    if (progress) progress(++done, static_cast<int>(choices.size()));
  }
  return out;
}

ExportDialog::ExportDialog(pipeline::ProductMap products,
                           const std::vector<std::string>& preselected,
                           io::ExportProvenance provenance, QWidget* parent)
    : QDialog(parent), products_(std::move(products)), provenance_(std::move(provenance)) {
  setWindowTitle(tr("Export products"));
  setObjectName("export_dialog");
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(new QLabel(tr("Products and formats (map edits applied):")));
  tree_ = new QTreeWidget;
  tree_->setHeaderLabels({tr("Product"), tr("Type")});
  tree_->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  for (const auto& [name, product] : products_) {
    const auto formats = export_formats(product);
    if (formats.empty()) continue;
    auto* item = new QTreeWidgetItem(tree_, {q(name), q(product.type_name())});
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable | Qt::ItemIsAutoTristate);
    const bool on = std::count(preselected.begin(), preselected.end(), name) > 0;
    for (std::size_t i = 0; i < formats.size(); ++i) {
      auto* f = new QTreeWidgetItem(item, {formats[i].label, formats[i].suffixes.join(" ")});
      f->setFlags(f->flags() | Qt::ItemIsUserCheckable);
      f->setData(0, Qt::UserRole, static_cast<int>(i));
      f->setCheckState(0, on ? Qt::Checked : Qt::Unchecked);
    }
    item->setExpanded(true);
  }
  layout->addWidget(tree_, 1);
  auto* row = new QHBoxLayout;
  row->addWidget(new QLabel(tr("Folder:")));
  folder_ = new QLineEdit(QDir::home().filePath("agrimap-export"));
  row->addWidget(folder_, 1);
  auto* browse = new QPushButton(tr("Browse…"));
  row->addWidget(browse);
  layout->addLayout(row);
  progress_ = new QProgressBar;
  progress_->setRange(0, 1);
  progress_->setValue(0);
  layout->addWidget(progress_);
  summary_ = new QPlainTextEdit;
  summary_->setReadOnly(true);
  summary_->setPlaceholderText(tr("The files written are listed here."));
  summary_->setMaximumHeight(140);
  layout->addWidget(summary_);
  auto* buttons = new QDialogButtonBox;
  export_ = buttons->addButton(tr("Export"), QDialogButtonBox::AcceptRole);
  cancel_button_ = buttons->addButton(QDialogButtonBox::Close);
  layout->addWidget(buttons);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString d = QFileDialog::getExistingDirectory(this, tr("Export into"), folder_->text());
    if (!d.isEmpty()) folder_->setText(d);
  });
  connect(export_, &QPushButton::clicked, this, [this] { (void)run(); });
  connect(cancel_button_, &QPushButton::clicked, this, [this] {
    if (running_) {
      cancel_ = true;
    } else {
      reject();
    }
  });
  resize(560, 480);
}

void ExportDialog::set_folder(const QString& dir) { folder_->setText(dir); }

void ExportDialog::select(const std::vector<std::string>& names) {
  for (int i = 0; i < tree_->topLevelItemCount(); ++i) {
    QTreeWidgetItem* item = tree_->topLevelItem(i);
    const bool on = std::count(names.begin(), names.end(), item->text(0).toStdString()) > 0;
    for (int c = 0; c < item->childCount(); ++c) {
      item->child(c)->setCheckState(0, on ? Qt::Checked : Qt::Unchecked);
    }
  }
}

std::vector<ExportChoice> ExportDialog::choices() const {
  std::vector<ExportChoice> out;
  for (int i = 0; i < tree_->topLevelItemCount(); ++i) {
    const QTreeWidgetItem* item = tree_->topLevelItem(i);
    ExportChoice c{item->text(0).toStdString(), {}};
    const auto formats = export_formats(products_.at(c.product));
    for (int k = 0; k < item->childCount(); ++k) {
      if (item->child(k)->checkState(0) != Qt::Checked) continue;
      c.formats.push_back(formats.at(item->child(k)->data(0, Qt::UserRole).toInt()));
    }
    if (!c.formats.empty()) out.push_back(std::move(c));
  }
  return out;
}

ExportSummary ExportDialog::run() {
  const auto chosen = choices();
  if (chosen.empty()) {
    summary_->setPlainText(tr("Nothing to export: tick a product's formats first."));
    return {};
  }
  running_ = true;
  cancel_ = false;
  export_->setEnabled(false);
  cancel_button_->setText(tr("Cancel"));
  progress_->setRange(0, static_cast<int>(chosen.size()));
  progress_->setValue(0);
  ExportSummary result;
  const QString dir = folder_->text();
  QEventLoop loop;
  QThread* worker = QThread::create([&] {
    result = export_products(products_, chosen, dir, provenance_, cancel_, [this](int d, int) {
      QMetaObject::invokeMethod(progress_, "setValue", Qt::QueuedConnection, Q_ARG(int, d));
    });
  });
  connect(worker, &QThread::finished, &loop, &QEventLoop::quit);
  worker->start();
  loop.exec();
  worker->wait();
  delete worker;
  running_ = false;
  export_->setEnabled(true);
  cancel_button_->setText(tr("Close"));
  QStringList lines;
  lines << tr("%n file(s) written to %1", "", static_cast<int>(result.written.size())).arg(dir);
  for (const auto& f : result.written) lines << "  " + QFileInfo(f).fileName();
  for (const auto& e : result.errors) lines << tr("Error: %1").arg(e);
  if (result.cancelled) lines << tr("Cancelled before the last products.");
  summary_->setPlainText(lines.join("\n"));
  return result;
}

QString ExportDialog::summary_text() const { return summary_->toPlainText(); }

}  // namespace agrimap::workbench

// The export dialog: the session's products (with the map edits applied) that have a file
// writer, the formats each can be written in, a target folder, progress with Cancel, and a
// summary of the files written.
//
// Files are made by run::export_product (core/io's writers, or the product's own Exportable)
// with the chosen formats as PRODUCT.FORMAT items — the same call and selection as
// `agrimap-cli run --formats` — into a staging folder inside the target, then renamed into
// place, so a cancelled or failed export leaves the folder's previous files as they were.
#pragma once

#include <QDialog>
#include <QStringList>
#include <atomic>
#include <string>
#include <vector>

#include "io/provenance.h"
#include "pipeline/product.h"

class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QTreeWidget;

namespace agrimap::workbench {

// A format a product can be written in: its label, io::FileFormat's name and the file suffixes
// it makes.
struct ExportFormat {
  QString label;
  QStringList suffixes;  // e.g. {".pgm", ".yaml"}; empty: every file (a plugin's own export)
  std::string name;      // "pgm", ...; "" for a plugin's own export (all its files)
};
// The formats of a product, by type (io::export_formats); empty when it has no writer.
std::vector<ExportFormat> export_formats(const pipeline::Product& product);

// One product and the formats chosen for it.
struct ExportChoice {
  std::string product;
  std::vector<ExportFormat> formats;
};
struct ExportSummary {
  QStringList written;  // absolute paths
  QStringList errors;   // one line each, naming the product
  bool cancelled = false;
};
// Writes the choices into `dir` (created when missing). `progress(done, total)` is called
// after each product; `cancel` is checked between products.
ExportSummary export_products(const pipeline::ProductMap& products,
                              const std::vector<ExportChoice>& choices, const QString& dir,
                              const io::ExportProvenance& provenance,
                              const std::atomic<bool>& cancel,
                              const std::function<void(int, int)>& progress = {});

class ExportDialog : public QDialog {
  Q_OBJECT

 public:
  // `preselected`: the pipeline's exports, ticked at first.
  ExportDialog(pipeline::ProductMap products, const std::vector<std::string>& preselected,
               io::ExportProvenance provenance, QWidget* parent = nullptr);

  void set_folder(const QString& dir);
  // Ticks exactly the named products (all their formats).
  void select(const std::vector<std::string>& products);
  std::vector<ExportChoice> choices() const;
  // Runs the export on a worker thread and waits for it (the dialog stays responsive).
  ExportSummary run();
  QString summary_text() const;

 private:
  pipeline::ProductMap products_;
  io::ExportProvenance provenance_;
  std::atomic<bool> cancel_{false};
  bool running_ = false;
  QTreeWidget* tree_;
  QLineEdit* folder_;
  QProgressBar* progress_;
  QPlainTextEdit* summary_;
  QPushButton *export_, *cancel_button_;
};

}  // namespace agrimap::workbench

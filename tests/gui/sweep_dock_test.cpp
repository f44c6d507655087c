// The Sweep dock (app/workbench/sweep_dock.h): a sweep.csv as a table, numbers sorted as
// numbers, the selected cell's map beside it, File > Open sweep table, bad files named.
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QMainWindow>
#include <QMenuBar>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include "workbench/sweep_dock.h"

namespace agrimap::gui_test {

using workbench::SweepDock;

class SweepDockTest : public QObject {
  Q_OBJECT

 private slots:
  void opens_the_table_and_shows_the_cell_map() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString a = "rec__voxel=0.05", b = "rec__voxel=0.1";
    QVERIFY(QDir(dir.path()).mkpath("cells/" + a));
    QVERIFY(QDir(dir.path()).mkpath("cells/" + b));
    QImage map(40, 20, QImage::Format_Grayscale8);
    map.fill(200);
    QVERIFY(map.save(dir.path() + "/cells/" + b + "/map.pgm", "PGM"));
    QFile csv(dir.path() + "/sweep.csv");
    QVERIFY(csv.open(QIODevice::WriteOnly));
    csv.write("cell,input,state,voxel,ape_rmse\n" + a.toUtf8() + ",\"/d/rec,1.bag\",done,0.05,9\n" +
              b.toUtf8() + ",\"/d/rec,1.bag\",done,0.1,10\n");
    csv.close();

    QMainWindow window;
    window.menuBar()->addMenu("&File");
    SweepDock* dock = SweepDock::install(&window);
    QCOMPARE(window.menuBar()->actions().first()->menu()->actions().size(), 1);
    QVERIFY(dock->open(csv.fileName()).ok());
    QCOMPARE(dock->rows(), 2);
    QCOMPARE(dock->headers(), QStringList({"cell", "input", "state", "voxel", "ape_rmse"}));
    auto* table = dock->findChild<QTableWidget*>();
    QCOMPARE(table->item(0, 1)->text(), QString("/d/rec,1.bag"));  // a quoted comma
    table->sortItems(4, Qt::DescendingOrder);                      // 10 above 9: numbers, not text
    QCOMPARE(table->item(0, 0)->text(), b);

    QSignalSpy selected(dock, &SweepDock::cell_selected);
    dock->select_row(0);
    QCOMPARE(selected.size(), 1);
    QCOMPARE(selected[0][0].toString(), dir.path() + "/cells/" + b);
    QCOMPARE(dock->shown_map(), dir.path() + "/cells/" + b + "/map.pgm");
    dock->select_row(1);  // a cell without a map
    QCOMPARE(dock->shown_map(), QString());
  }

  void names_a_bad_file() {
    SweepDock dock;
    auto s = dock.open("/nonexistent/sweep.csv");
    QVERIFY(!s.ok());
    QCOMPARE(QString::fromStdString(s.error()), QString("/nonexistent/sweep.csv: cannot be read"));
    QTemporaryDir dir;
    QFile csv(dir.path() + "/other.csv");
    QVERIFY(csv.open(QIODevice::WriteOnly));
    csv.write("a,b\n1,2\n");
    csv.close();
    s = dock.open(csv.fileName());
    QCOMPARE(QString::fromStdString(s.error()),
             csv.fileName() + ": not a sweep table (no 'cell' column)");
  }
};

}  // namespace agrimap::gui_test

QTEST_MAIN(agrimap::gui_test::SweepDockTest)
#include "sweep_dock_test.moc"

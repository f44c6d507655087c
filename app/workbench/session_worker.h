// Runs a pipeline::Session on its own thread so that long runs never freeze the UI. The UI
// thread calls the public methods; each is queued to the worker thread except pause() and
// cancel(), which act at once (Session's control calls are thread-safe).
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QThread>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "io/dataset.h"
#include "pipeline/session.h"
#include "workbench/session_snapshot.h"

namespace agrimap::workbench {

class SessionWorker : public QObject {
  Q_OBJECT

 public:
  explicit SessionWorker(QObject* parent = nullptr);
  ~SessionWorker() override;

  // Replaces the session: `pipeline` on `dataset` with its inputs bound to `streams` (pipeline
  // input -> dataset stream; unnamed inputs take the first stream of their type), `values`
  // over the defaults. Bound by run::bind_source, as `agrimap-cli run` binds them: a pipeline
  // without inputs (a simulator) needs no dataset.
  void open(std::shared_ptr<const pipeline::PipelineDef> pipeline,
            std::shared_ptr<io::Dataset> dataset, std::map<std::string, std::string> streams,
            pipeline::ParamValues values);
  void close();  // drops the session (e.g. before a new file opens)
  // Validates and applies; when the session had results, re-runs to where it was.
  void set_param(const std::string& key, const pipeline::ParamValue& value);
  // Several values at once, validated together (for `--set a=.. --set b=..` where each
  // alone would fail a cross-field check). Reported with an empty key.
  void set_params(const pipeline::ParamValues& values);
  // A project-supplied input (Session::set_input: the pose-graph corrections); a changed one
  // brings the results back up to date in the background, like a parameter change.
  void set_input(const std::string& name, const pipeline::Product& product);
  void step();
  void run();
  void run_to(double stamp);  // [s] frames with stamp <= `stamp`, then stops
  void reset();
  void pause();   // any thread: stops after the current frame
  void cancel();  // any thread: stops within the current frame
  // Blocks until the queued commands before it have run (tests, --screenshot).
  void wait_idle();
  bool busy() const { return pending_ > 0; }

 signals:
  void opened(QString error);  // empty on success
  void progress(agrimap::workbench::SessionSnapshot snapshot);
  void stopped(agrimap::workbench::SessionSnapshot snapshot,
               agrimap::workbench::SessionResult result);
  void param_checked(agrimap::workbench::ParamResult result);
  void log(int level, QString source, QString message);  // level: pipeline::LogLevel
  void busy_changed(bool busy);
  // After every frame the session finished (step, run, re-run): that frame's products.
  void frame_done(agrimap::workbench::FrameRecord record);

 private:
  template <class Fn>
  void queue(Fn fn);
  void apply_params(const std::string& key, const pipeline::ParamValues& values);
  SessionSnapshot snapshot() const;
  void finish(pipeline::RunOutcome outcome);
  void report_frame();  // emits frame_done when the session finished a new frame
  // One step, then `fn` (run or rerun) for the rest.
  pipeline::RunOutcome run_from_start(pipeline::RunOutcome (pipeline::Session::*fn)());

  QThread thread_;
  QObject* context_;  // lives on thread_: queued lambdas run there
  std::mutex mutex_;  // guards session_ against pause/cancel from the UI thread
  std::shared_ptr<pipeline::Session> session_;
  QElapsedTimer since_report_;  // [ms] throttles progress reports
  double fraction_ = 0.0;
  std::string what_;
  std::size_t reported_frames_ = 0;  // frames_done() at the last frame_done
  int pending_ = 0;                  // commands queued and not finished (UI thread only)
};

}  // namespace agrimap::workbench

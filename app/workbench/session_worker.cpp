#include "workbench/session_worker.h"

#include <QMetaObject>

#include "run/bind_source.h"

namespace agrimap::workbench {
namespace {

constexpr qint64 kReportEveryMs = 250;  // [ms] between progress reports during a run

QString q(const std::string& s) { return QString::fromStdString(s); }

}  // namespace

SessionWorker::SessionWorker(QObject* parent) : QObject(parent), context_(new QObject) {
  static const bool registered = [] {
    qRegisterMetaType<SessionSnapshot>();
    qRegisterMetaType<SessionResult>();
    qRegisterMetaType<ParamResult>();
    qRegisterMetaType<FrameRecord>();
    return true;
  }();
  (void)registered;
  thread_.setObjectName("agrimap-session");
  context_->moveToThread(&thread_);
  thread_.start();
}

SessionWorker::~SessionWorker() {
  cancel();
  thread_.quit();
  thread_.wait();
  delete context_;  // its thread has finished, so deleting it here is safe
}

template <class Fn>
void SessionWorker::queue(Fn fn) {
  if (++pending_ == 1) emit busy_changed(true);
  QMetaObject::invokeMethod(
      context_,
      [this, fn = std::move(fn)]() mutable {
        fn();
        // Posted after fn's signals, so the UI sees `stopped` before busy goes false.
        QMetaObject::invokeMethod(
            this,
            [this] {
              if (--pending_ == 0) emit busy_changed(false);
            },
            Qt::QueuedConnection);
      },
      Qt::QueuedConnection);
}

void SessionWorker::open(std::shared_ptr<const pipeline::PipelineDef> def,
                         std::shared_ptr<io::Dataset> dataset,
                         std::map<std::string, std::string> streams, pipeline::ParamValues values) {
  cancel();  // a run of the old session stops within its current frame
  queue([this, def = std::move(def), dataset = std::move(dataset), streams = std::move(streams),
         values = std::move(values)] {
    std::shared_ptr<pipeline::Session> next;
    QString error;
    const auto source = run::bind_source(*def, dataset, streams);
    if (!source.ok()) {
      error = q(source.error());
    } else {
      next = std::make_shared<pipeline::Session>(def, *source);
      next->context().set_log_callback([this](const pipeline::LogEntry& e) {
        emit log(static_cast<int>(e.level), q(e.source), q(e.message));
      });
      next->context().set_progress_callback([this](double fraction, const std::string& what) {
        fraction_ = fraction;
        what_ = what;
        report_frame();
        if (since_report_.elapsed() < kReportEveryMs) return;
        since_report_.restart();
        emit progress(snapshot());
      });
      if (auto issues = next->set_params(values); !issues.empty()) {
        error = tr("parameter '%1': %2").arg(q(issues[0].key), q(issues[0].message));
      }
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      session_ = next;
    }
    reported_frames_ = 0;
    emit opened(error);
    if (session_) emit stopped(snapshot(), {});
  });
}

void SessionWorker::close() {
  cancel();
  queue([this] {
    std::lock_guard<std::mutex> lock(mutex_);
    session_.reset();
  });
}

void SessionWorker::set_param(const std::string& key, const pipeline::ParamValue& value) {
  apply_params(key, {{key, value}});
}

void SessionWorker::set_params(const pipeline::ParamValues& values) { apply_params({}, values); }

void SessionWorker::apply_params(const std::string& key, const pipeline::ParamValues& values) {
  queue([this, key, values] {
    if (!session_) return;
    const bool had_results = session_->frames_done() > 0 || session_->batch_steps_done() > 0;
    ParamResult result{key, session_->set_params(values), {}};
    result.values = session_->params();
    emit param_checked(result);
    // A real change moved the cursor to the first frame: bring the results back up to date
    // in the background; the old layers stay on screen until the new products arrive.
    if (result.issues.empty() && had_results && session_->frames_done() == 0) {
      since_report_.restart();
      finish(run_from_start(&pipeline::Session::rerun));
    }
  });
}

void SessionWorker::set_input(const std::string& name, const pipeline::Product& product) {
  queue([this, name, product] {
    if (!session_) return;
    const bool had_results = session_->frames_done() > 0 || session_->batch_steps_done() > 0;
    session_->set_input(name, product);
    if (had_results && session_->frames_done() == 0) {
      since_report_.restart();
      finish(run_from_start(&pipeline::Session::rerun));
    }
  });
}

void SessionWorker::step() {
  queue([this] {
    if (!session_) return finish({pipeline::RunState::kFailed, tr("no session").toStdString()});
    finish(session_->step());
  });
}

void SessionWorker::run() {
  queue([this] {
    if (!session_) return finish({pipeline::RunState::kFailed, tr("no session").toStdString()});
    since_report_.restart();
    finish(run_from_start(&pipeline::Session::run));
  });
}

pipeline::RunOutcome SessionWorker::run_from_start(
    pipeline::RunOutcome (pipeline::Session::*fn)()) {
  // Session::step() clears a pause request left over from a moment when nothing ran (the
  // UI cannot know exactly when a run ends); run() and rerun() would stop at once on it.
  pipeline::RunOutcome o = session_->step();
  report_frame();  // run() reports the frames after this one through its progress
  if (o.state != pipeline::RunState::kIdle) return o;
  return ((*session_).*fn)();
}

void SessionWorker::run_to(double stamp) {
  queue([this, stamp] {
    if (!session_) return finish({pipeline::RunState::kFailed, tr("no session").toStdString()});
    since_report_.restart();
    pipeline::RunOutcome o{pipeline::RunState::kIdle, {}};
    // Session::run_to only goes forward: behind the cursor, start again from the first
    // frame (mostly cache hits).
    if (session_->frames_done() > 0 &&
        session_->source().stamp(session_->frames_done() - 1) > stamp) {
      session_->reset();
      reported_frames_ = 0;
    }
    o = session_->run_to(stamp);
    finish(o);
  });
}

void SessionWorker::reset() {
  queue([this] {
    if (!session_) return;
    session_->reset();
    reported_frames_ = 0;
    finish({pipeline::RunState::kIdle, {}});
  });
}

void SessionWorker::pause() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (session_) session_->pause();
}

void SessionWorker::cancel() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (session_) session_->cancel();
}

void SessionWorker::wait_idle() {
  QMetaObject::invokeMethod(
      context_, [] {}, Qt::BlockingQueuedConnection);
}

SessionSnapshot SessionWorker::snapshot() const {
  SessionSnapshot s;
  if (!session_) return s;
  s.products = session_->products();
  s.stats = session_->stats();
  s.frames_done = session_->frames_done();
  s.frames_total = session_->source().size();
  s.batch_done = session_->batch_steps_done();
  for (const auto& st : session_->pipeline().steps) {
    s.batch_total += st.kind == pipeline::StepKind::kBatch ? 1 : 0;
  }
  const auto& def = session_->pipeline();
  s.shown = !def.exports.empty() ? def.exports
            : def.steps.empty()  ? std::vector<std::string>{}
                                 : def.steps.back().outputs;
  s.fraction = fraction_;
  s.what = what_;
  s.finished = session_->finished();
  return s;
}

void SessionWorker::report_frame() {
  if (!session_) return;
  const std::size_t done = session_->frames_done();
  if (done < reported_frames_) reported_frames_ = 0;  // a re-run went back to the start
  if (done == reported_frames_ || done == 0) return;
  reported_frames_ = done;
  FrameRecord r;
  r.index = done - 1;
  r.stamp = session_->source().stamp(r.index);
  // Only what a frame made: batch products (trajectory, map) come with the snapshots.
  for (const auto& [name, p] : session_->products()) {
    bool batch = false;
    for (const auto& st : session_->pipeline().steps) {
      if (st.kind != pipeline::StepKind::kBatch) continue;
      for (const auto& out : st.outputs) batch = batch || out == name;
    }
    if (!batch) r.products.emplace(name, p);
  }
  emit frame_done(r);
}

void SessionWorker::finish(pipeline::RunOutcome outcome) {
  report_frame();
  emit stopped(snapshot(), SessionResult{outcome.state, outcome.error});
}

}  // namespace agrimap::workbench

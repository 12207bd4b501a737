#include "experiment/series/table1_series.h"

#include <algorithm>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "experiment/run/game_slots.h"
#include "experiment/series/line_log.h"

namespace pg::experiment {
namespace {

// How far the learning series is: the evaluations wait here for their checkpoints.
class LearningGate {
 public:
  void reached(int games_done) {
    {
      const std::lock_guard lock(mutex_);
      games_done_ = std::max(games_done_, games_done);
    }
    changed_.notify_all();
  }
  void finish() {
    {
      const std::lock_guard lock(mutex_);
      finished_ = true;
    }
    changed_.notify_all();
  }
  // True once `games` learning games are recorded; false when the learning ended short of them.
  bool waitFor(int games) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return games_done_ >= games || finished_; });
    return games_done_ >= games;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  int games_done_ = 0;
  bool finished_ = false;
};

void runInOrder(const LearningConfig& learning, const std::vector<PlannedEvaluation>& evaluations,
                PortAllocator& ports, std::ostream& log, const std::string& heading) {
  log << heading << ": learning, " << learning.games << " games\n";
  runLearning(learning, ports, log);
  for (const auto& planned : evaluations) {
    log << heading << ": evaluation of N = " << planned.n << ", " << planned.evaluation.games << " games\n";
    runEvaluation(planned.evaluation, ports, log);
  }
}

}  // namespace

void runTable1Games(LearningConfig learning, std::vector<PlannedEvaluation> evaluations, int jobs,
                    PortAllocator& ports, std::ostream& log, const std::string& heading) {
  if (jobs <= 1) return runInOrder(learning, evaluations, ports, log, heading);
  GameSlots slots(jobs);
  SharedLog shared(log);
  LearningGate gate;
  // The learning games are the chain every later N waits for: they keep one slot from first to last,
  // and the evaluations share the others (all of them once the learning is done).
  auto learning_slot = slots.acquire({});
  learning.on_game_recorded = [&gate](int games_done) { gate.reached(games_done); };
  std::exception_ptr learning_error, evaluation_error;
  {
    LineLog out(shared, "");
    out << heading << ": learning, " << learning.games << " games, with the evaluations beside it (" << jobs
        << " games at a time)\n";
    std::jthread learner([&, slot = std::move(learning_slot)]() mutable {
      LineLog learn_log(shared, "[learn] ");
      try {
        runLearning(learning, ports, learn_log);
      } catch (...) {
        learning_error = std::current_exception();
      }
      slot.reset();
      gate.finish();
    });
    try {
      for (auto& planned : evaluations) {
        if (!gate.waitFor(planned.n)) break;  // the learning stopped short: its error is thrown below
        out << heading << ": evaluation of N = " << planned.n << ", " << planned.evaluation.games << " games\n";
        planned.evaluation.slots = &slots;
        planned.evaluation.jobs = jobs;
        LineLog eval_log(shared, "[eval N=" + std::to_string(planned.n) + "] ");
        runEvaluation(planned.evaluation, ports, eval_log);
      }
    } catch (...) {
      evaluation_error = std::current_exception();
    }
  }  // the learner is joined here
  if (learning_error) std::rethrow_exception(learning_error);
  if (evaluation_error) std::rethrow_exception(evaluation_error);
}

}  // namespace pg::experiment

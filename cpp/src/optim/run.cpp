#include "run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "harmonav/cancel.hpp"
#include "harmonav/error.hpp"
#include "harmonav/names.hpp"

namespace harmonav::optim {

void Termination::validate() const {
  require(iterations >= 1, "iterations", "must be >= 1, got " + std::to_string(iterations));
  require(!std::isnan(target_cost), "target_cost", "must not be NaN");
  require(!std::isnan(max_seconds) && max_seconds > 0.0, "max_seconds",
          "must be > 0 (infinity: no limit), got " + harmonav::detail::to_text(max_seconds));
  require(max_evaluations >= 0, "max_evaluations",
          "must be >= 0 (0: no limit), got " + std::to_string(max_evaluations));
}

namespace {
constexpr NameTable<StopReason, 5> stop_reason_names{{{{StopReason::iterations, "iterations"},
                                                       {StopReason::target_cost, "target_cost"},
                                                       {StopReason::time, "time"},
                                                       {StopReason::evaluations, "evaluations"},
                                                       {StopReason::callback, "callback"}}}};
}  // namespace

std::string to_string(StopReason v) { return stop_reason_names.name(v); }

void RunOptions::validate() const {
  require(threads >= 0, "threads", "must be >= 0 (0: one per hardware thread), got " + std::to_string(threads));
  require(threads <= 1024, "threads", "must be <= 1024, got " + std::to_string(threads));
}

namespace detail {

Run::Run(std::string optimizer, const Problem& problem, const Termination& termination, const RunOptions& options)
    : optimizer_(std::move(optimizer)),
      problem_(problem),
      termination_(termination),
      options_(options),
      bounds_(problem.bounds()),
      start_(std::chrono::steady_clock::now()) {
  termination_.validate();
  options_.validate();
  bounds_.validate();
  range_ = bounds_.range();
  const int threads = resolve_threads(options_.threads);
  parallel_ = threads > 1 && problem_.thread_safe();
  if (parallel_) pool_ = std::make_unique<ThreadPool>(threads);
  if (options_.record_history)
    history_.reserve(static_cast<std::size_t>(std::min<long>(termination_.iterations, 100000) + 1));
}

void Run::evaluate(Eigen::Ref<Eigen::MatrixXd> X, Eigen::Ref<Eigen::VectorXd> out) {
  cancel::check();  // Ctrl-C between iterations (the simulations poll within them)
  const int m = static_cast<int>(X.cols());
  long spent = 0;
  if (!parallel_ || m < 2) {
    spent = problem_.evaluate(X, out);
  } else {
    // contiguous blocks of columns, one per thread; every candidate is evaluated
    // independently, so the split does not change any cost
    const int chunks = std::min(m, pool_->size());
    std::vector<long> counts(static_cast<std::size_t>(chunks), 0);
    pool_->parallel_for(chunks, [&](int c) {
      const int begin = static_cast<int>(static_cast<long>(m) * c / chunks);
      const int end = static_cast<int>(static_cast<long>(m) * (c + 1) / chunks);
      auto block = X.middleCols(begin, end - begin);
      auto costs = out.segment(begin, end - begin);
      counts[c] = problem_.evaluate(block, costs);
    });
    for (long c : counts) spent += c;
  }
  for (int i = 0; i < m; ++i)
    if (std::isnan(out[i])) out[i] = std::numeric_limits<double>::infinity();
  evaluations_ += spent;
  candidates_ += m;
}

bool Run::record(long g, const Eigen::Ref<const Eigen::VectorXd>& costs, double best, IterationRecord rec) {
  completed_ = g;
  rec.iteration = g;
  rec.evaluations = evaluations_;
  rec.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  rec.best = best;
  double sum = 0.0, worst = -std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < costs.size(); ++i) {
    sum += costs[i];
    worst = std::max(worst, costs[i]);
  }
  rec.mean = sum / static_cast<double>(costs.size());
  rec.worst = worst;
  if (options_.record_history) history_.push_back(rec);
  if (options_.callback && !options_.callback(rec)) {
    reason_ = StopReason::callback;
    return true;
  }
  if (best <= termination_.target_cost) {
    reason_ = StopReason::target_cost;
    return true;
  }
  if (termination_.max_evaluations > 0 && evaluations_ >= termination_.max_evaluations) {
    reason_ = StopReason::evaluations;
    return true;
  }
  if (rec.seconds >= termination_.max_seconds) {
    reason_ = StopReason::time;
    return true;
  }
  if (g >= termination_.iterations) {
    reason_ = StopReason::iterations;
    return true;
  }
  return false;
}

Result Run::finish(const Eigen::Ref<const Eigen::MatrixXd>& population, const Eigen::Ref<const Eigen::VectorXd>& costs,
                   const Eigen::Ref<const Eigen::VectorXd>& best_x, double best_cost) {
  Result r;
  r.optimizer = optimizer_;
  r.best_x = best_x;
  r.best_cost = best_cost;
  r.iterations = completed_;
  r.evaluations = evaluations_;
  r.candidates = candidates_;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  r.stop_reason = reason_;
  r.history = std::move(history_);
  // population sorted best first (stable: ties keep their order)
  std::vector<int> order(static_cast<std::size_t>(costs.size()));
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return costs[a] < costs[b]; });
  r.population.resize(population.rows(), population.cols());
  r.costs.resize(costs.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    r.population.col(static_cast<Eigen::Index>(i)) = population.col(order[i]);
    r.costs[static_cast<Eigen::Index>(i)] = costs[order[i]];
  }
  return r;
}

}  // namespace detail
}  // namespace harmonav::optim

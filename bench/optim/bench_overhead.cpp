// Optimiser overhead per evaluation on a near-free objective (dimension 60,
// HMS / population 10, 200 iterations). Usage: bench_optim_overhead [repeats]
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "harmonav/optim/genetic.hpp"
#include "harmonav/optim/harmony_search.hpp"
#include "harmonav/optim/pso.hpp"

using namespace harmonav;

namespace {
// cost = x_0: near free, so the time is the optimiser's own
class NearFree : public optim::Problem {
 public:
  optim::Bounds bounds() const override { return optim::Bounds::uniform(60, -1.0, 1.0); }
  void cost(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::VectorXd> out) const override {
    for (Eigen::Index c = 0; c < X.cols(); ++c) out[c] = X(0, c);
  }
};

template <class Opt>
void time_it(const char* label, const Opt& opt, int repeats) {
  NearFree p;
  double best = 1e300;
  long evals = 0;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto res = opt.minimize(p, optim::RunOptions{static_cast<std::uint64_t>(r), 1, true, {}});
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    evals = res.evaluations;
    best = std::min(best, s / static_cast<double>(res.evaluations));
  }
  std::printf("%-5s %6ld evaluations per run, %.3f us per evaluation (best of %d)\n", label, evals, best * 1e6,
              repeats);
}
}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::atoi(argv[1]) : 20;
  optim::DyHSParams d;
  time_it("DyHS", optim::DyHS(d), repeats);
  optim::HSParams h;
  h.iterations = 2000;
  time_it("HS", optim::HS(h), repeats);
  optim::IHSParams i;
  i.iterations = 2000;
  time_it("IHS", optim::IHS(i), repeats);
  time_it("GA", optim::GA(optim::GAParams{}), repeats);
  time_it("PSO", optim::PSO(optim::PSOParams{}), repeats);
  return 0;
}

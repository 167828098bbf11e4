// Fuzzy evaluation alone: harmonav's TSSystem against fuzzylite's Engine::process
// on the same rule base (2 inputs x 5 triangular MFs, 25 rules, zero-order
// Sugeno, product t-norm, weighted average), measured in the same run.
//
// The fuzzylite engine is built by importing harmonav's .fis export, so both
// evaluate the same system; the outputs are compared before timing.
//
// Usage: bench_fuzzy_vs_fuzzylite [evaluations]
#include <fl/Headers.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include "harmonav/fuzzy/export.hpp"
#include "harmonav/fuzzy/ts_system.hpp"
#include "harmonav/rng.hpp"

using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  const long n = argc > 1 ? std::atol(argv[1]) : 2000000;
  using namespace harmonav::fuzzy;
  Eigen::VectorXd theta(25);
  for (int l = 0; l < 25; ++l) theta[l] = std::sin(0.7 * l);
  const TSSystem system({Partition::uniform(5), Partition::uniform(5)}, theta, Eigen::Vector2d(1.0, 1.0), 1.0);

  fl::FisImporter importer;
  std::unique_ptr<fl::Engine> engine(importer.fromString(to_fis(system, "bench", {"e", "r"}, "u")));
  fl::InputVariable* in_e = engine->getInputVariable("e");
  fl::InputVariable* in_r = engine->getInputVariable("r");
  fl::OutputVariable* out = engine->getOutputVariable("u");

  harmonav::Rng rng(1);
  std::vector<double> xs(2 * 4096);
  for (auto& v : xs) v = rng.uniform(-1.0, 1.0);
  const std::size_t mask = 4095;

  // same outputs (fuzzylite drops rules below its epsilon 1e-6: compare loosely)
  Firing firing = system.make_firing();
  for (std::size_t i = 0; i < 1000; ++i) {
    const double* x = &xs[2 * i];
    in_e->setValue(x[0]);
    in_r->setValue(x[1]);
    engine->process();
    const double a = out->getValue(), b = system.evaluate(x, firing);
    if (std::abs(a - b) > 1e-5) {
      std::fprintf(stderr, "outputs differ at (%g, %g): fuzzylite %.12g, harmonav %.12g\n", x[0], x[1], a, b);
      return 1;
    }
  }

  double sink = 0.0;
  auto t0 = Clock::now();
  for (long i = 0; i < n; ++i) sink += system.evaluate(&xs[2 * (i & mask)], firing);
  const double t_h = std::chrono::duration<double>(Clock::now() - t0).count();

  const long nf = n / 20;
  t0 = Clock::now();
  for (long i = 0; i < nf; ++i) {
    const double* x = &xs[2 * (i & mask)];
    in_e->setValue(x[0]);
    in_r->setValue(x[1]);
    engine->process();
    sink += out->getValue();
  }
  const double t_f = std::chrono::duration<double>(Clock::now() - t0).count();

  const double ns_h = 1e9 * t_h / n, ns_f = 1e9 * t_f / nf;
  std::printf("harmonav TSSystem::evaluate      %10.1f ns per evaluation\n", ns_h);
  std::printf("fuzzylite Engine::process        %10.1f ns per evaluation\n", ns_f);
  std::printf("ratio fuzzylite / harmonav       %10.1fx\n", ns_f / ns_h);
  std::printf("(checksum %.6g)\n", sink);
  return 0;
}

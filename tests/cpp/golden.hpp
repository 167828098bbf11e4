// Golden files under tests/data (written by tests/data/make_golden.py from an
// independent implementation of the paper's equations), shared with pytest.
#pragma once

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "harmonav/control/controller_io.hpp"

namespace golden {

inline std::string path(const std::string& name) { return std::string(HARMONAV_TEST_DATA) + "/" + name; }

inline std::vector<double> split_numbers(const std::string& line) {
  std::vector<double> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(std::stod(cell));
  return out;
}

struct UcRow {
  std::vector<double> x;
  double u;
};

struct UcGolden {
  harmonav::fuzzy::TSSystem system;
  std::vector<UcRow> rows;
};

inline UcGolden load_uc() {
  const auto controller = harmonav::control::load_controller(path("golden_controller.json"));
  UcGolden g{controller.fuzzy(), {}};
  std::ifstream in(path("golden_uc.csv"));
  if (!in) throw std::runtime_error("missing golden_uc.csv");
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto v = split_numbers(line);
    g.rows.push_back({{v[0], v[1]}, v[2]});
  }
  return g;
}

struct SimGolden {
  std::vector<std::vector<double>> rows;  // t, r, rdot, q, e, u, u_c, u_s, v_e
  double iae{0.0};
  std::vector<double> theta;
};

inline SimGolden load_sim(const std::string& mode) {
  SimGolden g;
  std::ifstream in(path("golden_sim_" + mode + ".csv"));
  if (!in) throw std::runtime_error("missing golden_sim_" + mode + ".csv");
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    if (line.rfind("# iae,", 0) == 0) {
      g.iae = std::stod(line.substr(6));
    } else if (line.rfind("# theta,", 0) == 0) {
      g.theta = split_numbers(line.substr(8));
    } else if (!line.empty()) {
      g.rows.push_back(split_numbers(line));
    }
  }
  return g;
}

}  // namespace golden

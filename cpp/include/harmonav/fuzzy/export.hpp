// harmonav::fuzzy: exchange of a Takagi-Sugeno system with other tools
// (MATLAB / fuzzylite .fis both ways, a C header out).
#pragma once

#include <string>
#include <vector>

#include "harmonav/fuzzy/ts_system.hpp"

namespace harmonav::fuzzy {

//! MATLAB Fuzzy Logic Toolbox .fis text: Type 'sugeno', AndMethod 'prod',
//! DefuzzMethod 'wtaver', one constant output MF per present rule. The input
//! gains are folded into the MF parameters, so the .fis takes raw (unscaled)
//! inputs; the output gain is folded into the constants. The outer MFs of a
//! triangular partition become trapmf shoulders so that inputs outside the
//! range saturate as they do here. Absent MFs and their rules are left out.
std::string to_fis(const TSSystem& system, const std::string& name = "harmonav",
                   const std::vector<std::string>& input_names = {}, const std::string& output_name = "u");

//! Names read from a .fis file along with its fuzzy system.
struct FisInfo {
  std::string name;                      //!< [System] Name
  std::vector<std::string> input_names;  //!< [Input<i>] Name, in input order
  std::string output_name;               //!< [Output1] Name
  //! [Input<i>] MF names, in the order of the system's partition (sorted by
  //! peak for a recovered triangular partition).
  std::vector<std::vector<std::string>> mf_names;
};

//! Reads MATLAB Fuzzy Logic Toolbox .fis text (as written by MATLAB, by
//! fuzzylite's FisExporter or by to_fis) holding a zero-order Sugeno system:
//! Type 'sugeno', one output whose MFs are constants (or linear with zero
//! coefficients on the inputs), DefuzzMethod 'wtaver', AndMethod 'prod', AND
//! rules of weight 1 covering every combination of input MFs once.
//!
//! An input whose MFs form a triangular partition of a range symmetric about 0
//! (each triangle's feet on its neighbours' peaks, shoulders or half triangles
//! at the range ends, as to_fis writes them) becomes a triangular Partition
//! with input gain 1 / (range end): inputs beyond the range saturate. Other
//! inputs take trimf, gaussmf and sigmf as they are (gain 1). A rule with a
//! 0 (don't care) antecedent stands for every MF of that input, where the MFs
//! are such a partition of unity. Anything else (mamdani, first-order outputs,
//! min t-norm, OR or negated antecedents, rule weights other than 1, other MF
//! types, an incomplete or contradictory rule base) throws ConfigError naming
//! the section, the line and what cannot be represented.
TSSystem from_fis(const std::string& text, FisInfo* info = nullptr);

//! from_fis on the contents of a file; errors name the file as their source.
TSSystem load_fis(const std::string& path, FisInfo* info = nullptr);

//! A self-contained C99 header defining `double <symbol>(const double *inputs)`
//! which returns u_c for raw inputs, with no dependency beyond <math.h> (only
//! included when a Gaussian or sigmoid MF needs exp). `symbol` must be a C identifier.
std::string to_c_header(const TSSystem& system, const std::string& symbol);

}  // namespace harmonav::fuzzy

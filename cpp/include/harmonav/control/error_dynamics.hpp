// harmonav::control: the desired error dynamics and its Lyapunov matrix (sect. 2).
#pragma once

#include <Eigen/Core>

namespace harmonav::control {

//! Error vector e = (e, e', ..., e^(n-1)) with the desired closed-loop error
//! dynamics e^(n) + k_n e^(n-1) + ... + k_1 e = 0, i.e. e' = Lambda e with the
//! companion matrix Lambda; P > 0 solves Lambda^T P + P Lambda = -Q.
class ErrorDynamics {
 public:
  //! k = (k_1, ..., k_n): s^n + k_n s^(n-1) + ... + k_1 must be Hurwitz;
  //! Q symmetric positive definite (n x n). Throws ConfigError otherwise, or
  //! when the Lyapunov residual exceeds 1e-9 relative.
  ErrorDynamics(Eigen::VectorXd k, Eigen::MatrixXd Q);
  //! With P given instead of Q: Q = -(Lambda^T P + P Lambda) must be positive definite.
  static ErrorDynamics from_P(Eigen::VectorXd k, Eigen::MatrixXd P);
  //! k for the polynomial (s + pole)^n, pole > 0: all roots at -pole.
  static Eigen::VectorXd gains_for_repeated_pole(int n, double pole);

  int order() const noexcept { return static_cast<int>(k_.size()); }
  const Eigen::VectorXd& k() const noexcept { return k_; }
  const Eigen::MatrixXd& Q() const noexcept { return Q_; }
  const Eigen::MatrixXd& P() const noexcept { return P_; }
  const Eigen::MatrixXd& companion() const noexcept { return Lambda_; }
  //! p_n, the last column of P (eq. 9).
  const Eigen::VectorXd& p_n() const noexcept { return p_n_; }
  //! ||Lambda^T P + P Lambda + Q||_F / ||Q||_F.
  double residual() const;
  //! The roots of s^n + k_n s^(n-1) + ... + k_1 (real and imaginary parts, n x 2).
  Eigen::MatrixXd poles() const;

  //! V_e = e^T P e / 2 for e (n values).
  double lyapunov_value(const double* e) const noexcept;

 private:
  ErrorDynamics() = default;
  void check_hurwitz() const;
  Eigen::VectorXd k_;
  Eigen::MatrixXd Q_, P_, Lambda_;
  Eigen::VectorXd p_n_;
};

//! Companion matrix of the error dynamics for gains k.
Eigen::MatrixXd companion_matrix(const Eigen::VectorXd& k);
//! Solves A^T P + P A = -Q for P (Kronecker form, small n).
Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q);

}  // namespace harmonav::control

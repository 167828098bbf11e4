#include "harmonav/control/error_dynamics.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>

#include "harmonav/error.hpp"

namespace harmonav::control {

Eigen::MatrixXd companion_matrix(const Eigen::VectorXd& k) {
  const Eigen::Index n = k.size();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index i = 0; i + 1 < n; ++i) A(i, i + 1) = 1.0;
  A.row(n - 1) = -k.transpose();
  return A;
}

Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q) {
  const Eigen::Index n = A.rows();
  // vec(A^T P + P A) = (I kron A^T + A^T kron I) vec(P)
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n * n, n * n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      K.block(i * n, j * n, n, n) += I(i, j) * A.transpose();
      K.block(i * n, j * n, n, n) += A(j, i) * I;
    }
  Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(Q.data(), n * n);
  Eigen::VectorXd p = K.fullPivLu().solve(-q);
  Eigen::MatrixXd P = Eigen::Map<Eigen::MatrixXd>(p.data(), n, n);
  return 0.5 * (P + P.transpose());
}

namespace {

void check_square_finite(const Eigen::MatrixXd& M, Eigen::Index n, const std::string& name) {
  require(M.rows() == n && M.cols() == n, name,
          "must be " + std::to_string(n) + " x " + std::to_string(n) + ", got " + std::to_string(M.rows()) + " x " +
              std::to_string(M.cols()));
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      require_finite(M(i, j), name + "[" + std::to_string(i) + "][" + std::to_string(j) + "]");
}

void check_spd(const Eigen::MatrixXd& M, const std::string& name) {
  const double scale = std::max(1.0, M.cwiseAbs().maxCoeff());
  require((M - M.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * scale, name, "must be symmetric");
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(M);
  require(eig.eigenvalues().minCoeff() > 0.0, name,
          "must be positive definite, smallest eigenvalue " + detail::to_text(eig.eigenvalues().minCoeff()));
}

}  // namespace

void ErrorDynamics::check_hurwitz() const {
  const Eigen::MatrixXd roots = poles();
  for (Eigen::Index i = 0; i < roots.rows(); ++i)
    require(roots(i, 0) < 0.0, "k",
            "s^n + k_n s^(n-1) + ... + k_1 is not Hurwitz: root " + detail::to_text(roots(i, 0)) +
                (roots(i, 1) != 0.0 ? (roots(i, 1) > 0 ? " + " : " - ") + detail::to_text(std::abs(roots(i, 1))) + "i"
                                    : std::string()) +
                " is not in the open left half plane");
}

ErrorDynamics::ErrorDynamics(Eigen::VectorXd k, Eigen::MatrixXd Q) : k_(std::move(k)), Q_(std::move(Q)) {
  require(k_.size() >= 1, "k", "needs at least one gain");
  for (Eigen::Index i = 0; i < k_.size(); ++i) require_finite(k_[i], indexed("k", i));
  check_square_finite(Q_, k_.size(), "Q");
  check_spd(Q_, "Q");
  Lambda_ = companion_matrix(k_);
  check_hurwitz();
  P_ = solve_lyapunov(Lambda_, Q_);
  const double res = residual();
  require(res < 1e-9, "P", "Lyapunov equation residual " + detail::to_text(res) + " exceeds 1e-9");
  check_spd(P_, "P");
  p_n_ = P_.col(P_.cols() - 1);
}

ErrorDynamics ErrorDynamics::from_P(Eigen::VectorXd k, Eigen::MatrixXd P) {
  ErrorDynamics d;
  d.k_ = std::move(k);
  require(d.k_.size() >= 1, "k", "needs at least one gain");
  for (Eigen::Index i = 0; i < d.k_.size(); ++i) require_finite(d.k_[i], indexed("k", i));
  check_square_finite(P, d.k_.size(), "P");
  check_spd(P, "P");
  d.P_ = std::move(P);
  d.Lambda_ = companion_matrix(d.k_);
  d.check_hurwitz();
  Eigen::MatrixXd Q = -(d.Lambda_.transpose() * d.P_ + d.P_ * d.Lambda_);
  d.Q_ = 0.5 * (Q + Q.transpose());
  check_spd(d.Q_, "P");  // P must make Q positive definite
  d.p_n_ = d.P_.col(d.P_.cols() - 1);
  return d;
}

Eigen::VectorXd ErrorDynamics::gains_for_repeated_pole(int n, double pole) {
  require(n >= 1, "n", "order must be >= 1");
  require_positive(pole, "pole");
  // (s + p)^n = sum_j C(n, j) p^(n-j) s^j ; k_{j+1} is the coefficient of s^j, j < n
  Eigen::VectorXd k(n);
  double binom = 1.0;  // C(n, 0)
  for (int j = 0; j < n; ++j) {
    k[j] = binom * std::pow(pole, n - j);
    binom = binom * (n - j) / (j + 1);
  }
  return k;
}

double ErrorDynamics::residual() const {
  const Eigen::MatrixXd R = Lambda_.transpose() * P_ + P_ * Lambda_ + Q_;
  return R.norm() / Q_.norm();
}

Eigen::MatrixXd ErrorDynamics::poles() const {
  Eigen::EigenSolver<Eigen::MatrixXd> es(companion_matrix(k_), false);
  Eigen::MatrixXd out(k_.size(), 2);
  out.col(0) = es.eigenvalues().real();
  out.col(1) = es.eigenvalues().imag();
  return out;
}

double ErrorDynamics::lyapunov_value(const double* e) const noexcept {
  const Eigen::Index n = k_.size();
  double v = 0.0;
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) v += e[i] * P_(i, j) * e[j];
  return 0.5 * v;
}

}  // namespace harmonav::control

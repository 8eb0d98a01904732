#include "lag/math/riccati.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

namespace lag {

RiccatiSolution solveDiscreteRiccati(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                     const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R) {
  const Eigen::Index n = A.rows();
  if (A.cols() != n || B.rows() != n || Q.rows() != n || Q.cols() != n || R.rows() != B.cols() ||
      R.cols() != B.cols()) {
    throw std::invalid_argument("solveDiscreteRiccati: inconsistent matrix sizes");
  }
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);

  // doubling (Chu, Fan & Lin 2005): A_k → 0, G_k → the dual solution, H_k → P
  Eigen::MatrixXd Ak = A;
  Eigen::MatrixXd Gk = B * R.ldlt().solve(B.transpose());
  Eigen::MatrixXd Hk = Q;
  constexpr int kMaxIterations = 100;
  constexpr double kTolerance = 1e-14;
  RiccatiSolution solution;
  bool converged = false;
  for (int k = 0; k < kMaxIterations && !converged; ++k) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> W(I + Gk * Hk);
    const Eigen::MatrixXd WinvA = W.solve(Ak);
    const Eigen::MatrixXd WinvG = W.solve(Gk);
    const Eigen::MatrixXd H_next = Hk + Ak.transpose() * Hk * WinvA;
    Gk = Gk + Ak * WinvG * Ak.transpose();
    Ak = Ak * WinvA;
    converged = (H_next - Hk).norm() <= kTolerance * H_next.norm();
    Hk = 0.5 * (H_next + H_next.transpose());
    solution.iterations = k + 1;
  }
  if (!converged) {
    throw std::runtime_error("solveDiscreteRiccati: doubling did not converge in " +
                             std::to_string(kMaxIterations) + " iterations");
  }

  // the answer must satisfy the equation it solves
  const Eigen::MatrixXd& P = Hk;
  const Eigen::MatrixXd S = R + B.transpose() * P * B;
  const Eigen::MatrixXd K = S.ldlt().solve(B.transpose() * P * A);
  const Eigen::MatrixXd rhs = A.transpose() * P * A - A.transpose() * P * B * K + Q;
  solution.residual = (rhs - P).norm() / std::max(1.0, P.norm());
  if (!(solution.residual < 1e-9)) {
    throw std::runtime_error("solveDiscreteRiccati: residual " + std::to_string(solution.residual) +
                             " too large");
  }

  // and the closed loop it gives must be stable
  const Eigen::VectorXcd poles = (A - B * K).eigenvalues();
  if (!(poles.cwiseAbs().maxCoeff() < 1.0)) {
    throw std::runtime_error("solveDiscreteRiccati: closed loop is not stable");
  }
  solution.P = P;
  return solution;
}

}  // namespace lag

// Discrete-time algebraic Riccati equation.
#pragma once

#include <Eigen/Core>

namespace lag {

struct RiccatiSolution {
  Eigen::MatrixXd P;      // the stabilising solution
  int iterations = 0;     // doubling steps taken
  double residual = 0.0;  // ‖DARE(P) − P‖ / ‖P‖ at the end
};

// Solves P = AᵀPA − AᵀPB (R + BᵀPB)⁻¹ BᵀPA + Q for the stabilising P (Q ⪰ 0, R ≻ 0) by the
// structure-preserving doubling algorithm: it converges quadratically, where the plain Riccati
// recursion needs tens of thousands of iterations for a 1 ms preview controller whose
// closed-loop poles sit close to 1. Throws std::runtime_error if it does not converge, if the
// result does not satisfy the equation, or if A − BK is not stable.
RiccatiSolution solveDiscreteRiccati(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                     const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

}  // namespace lag

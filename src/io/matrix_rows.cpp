#include "io/matrix_rows.h"

namespace rgeso::io {

MatrixRows rows_of(const Eigen::MatrixXd& M) {
  MatrixRows rows(static_cast<std::size_t>(M.rows()));
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index j = 0; j < M.cols(); ++j) rows[static_cast<std::size_t>(i)].push_back(M(i, j));
  return rows;
}

}  // namespace rgeso::io

#include "output/matrix_market.hpp"

#include "output/atomic_file.hpp"

namespace hygear::output {

void write_matrix_market(const std::string& path, const SpMat& A, const std::string& comment) {
  AtomicFile file(path);
  std::ostream& out = file.stream();
  out.precision(17);
  out << "%%MatrixMarket matrix coordinate real general\n% " << comment << '\n';
  out << A.rows() << ' ' << A.cols() << ' ' << A.nonZeros() << '\n';
  for (int j = 0; j < A.outerSize(); ++j)
    for (SpMat::InnerIterator it(A, j); it; ++it)
      out << it.row() + 1 << ' ' << j + 1 << ' ' << it.value() << '\n';
  file.commit();
}

void write_matrix_market(const std::string& path, const Vec& v, const std::string& comment) {
  AtomicFile file(path);
  std::ostream& out = file.stream();
  out.precision(17);
  out << "%%MatrixMarket matrix array real general\n% " << comment << '\n';
  out << v.size() << " 1\n";
  for (int i = 0; i < v.size(); ++i) out << v(i) << '\n';
  file.commit();
}

}  // namespace hygear::output

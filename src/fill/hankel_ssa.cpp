#include <papilio/fill/hankel_ssa.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

namespace papilio::fill {
namespace {

// Oversampling of the subspace iteration: r + this many vectors are iterated, the top r kept.
constexpr Eigen::Index k_oversample = 4;
// Power steps of the first, cold subspace iteration; later ones take one, warm-started.
constexpr int k_cold_power_steps = 4;

// First frame of every embedded window: 0, s, 2s, ... and always N - W, so every frame is covered.
std::vector<Eigen::Index> window_starts(Eigen::Index n_frames, Eigen::Index window, Eigen::Index stride) {
  std::vector<Eigen::Index> starts;
  for (Eigen::Index k = 0; k + window <= n_frames; k += stride) starts.push_back(k);
  if (starts.back() + window < n_frames) starts.push_back(n_frames - window);
  return starts;
}

// The trajectory matrix: column j is the window at starts[j], row c * W + l = channel c, lag l.
void embed(const Eigen::MatrixXd& y, Eigen::Index window, const std::vector<Eigen::Index>& starts, Eigen::MatrixXd& h) {
  h.resize(window * y.cols(), Eigen::Index(starts.size()));
  for (Eigen::Index j = 0; j < h.cols(); ++j)
    for (Eigen::Index c = 0; c < y.cols(); ++c) h.col(j).segment(c * window, window) = y.col(c).segment(starts[std::size_t(j)], window);
}

Eigen::MatrixXd orthonormal_basis(const Eigen::MatrixXd& y) {
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(y);
  return qr.householderQ() * Eigen::MatrixXd::Identity(y.rows(), y.cols());
}

Eigen::MatrixXd random_start(Eigen::Index rows, Eigen::Index cols, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd q(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) q(i, j) = normal(rng);
  return q;
}

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The leading r left singular vectors of h, by `power_steps` subspace steps from q (warm start)
// and an exact SVD inside the subspace (the eigenvectors of B B^T, B = q^T h); q is updated for
// the next call. Returned row-major: the solver reads it a row (one matrix row) at a time.
RowMatrix leading_subspace(const Eigen::MatrixXd& h, Eigen::Index rank, int power_steps, Eigen::MatrixXd& q) {
  for (int step = 0; step < power_steps; ++step) q = orthonormal_basis(h * (h.transpose() * q));
  const Eigen::MatrixXd b = q.transpose() * h;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(b * b.transpose());
  q = q * eig.eigenvectors().rowwise().reverse();  // descending
  return q.leftCols(rank);
}

// Where the unknown entries sit in the trajectory matrix: for column j, entries [begin[j], begin[j+1])
// of (unknown index, row).
struct Placement {
  std::vector<std::size_t> begin;
  std::vector<std::pair<std::size_t, Eigen::Index>> entries;
  std::vector<double> count;  // windows covering each unknown
};

struct Unknown {
  Eigen::Index frame, channel;
};

Placement place(const std::vector<Unknown>& unknowns, Eigen::Index window, const std::vector<Eigen::Index>& starts) {
  Placement p;
  p.count.assign(unknowns.size(), 0.0);
  p.begin.assign(starts.size() + 1, 0);
  std::vector<std::vector<std::pair<std::size_t, Eigen::Index>>> by_column(starts.size());
  for (std::size_t u = 0; u < unknowns.size(); ++u) {
    const Eigen::Index f = unknowns[u].frame;
    const auto lo = std::lower_bound(starts.begin(), starts.end(), f - window + 1);
    const auto hi = std::upper_bound(starts.begin(), starts.end(), f);
    for (auto it = lo; it != hi; ++it) {
      by_column[std::size_t(it - starts.begin())].push_back({u, unknowns[u].channel * window + f - *it});
      p.count[u] += 1.0;
    }
  }
  for (std::size_t j = 0; j < starts.size(); ++j) {
    p.begin[j + 1] = p.begin[j] + by_column[j].size();
    p.entries.insert(p.entries.end(), by_column[j].begin(), by_column[j].end());
  }
  return p;
}

// The normal operator of min sum_j |(I - U U^T) h_j|^2 over the unknown entries: (A z)_u =
// count_u z_u - sum_j U[row_j(u)] . (U^T Z_j), Z_j the unknowns of column j (known entries 0).
Eigen::VectorXd apply_normal(const Placement& p, const RowMatrix& u_basis, const Eigen::VectorXd& z) {
  Eigen::VectorXd out = Eigen::Map<const Eigen::VectorXd>(p.count.data(), Eigen::Index(p.count.size())).cwiseProduct(z);
  const Eigen::Index r = u_basis.cols();
  std::vector<double> w(static_cast<std::size_t>(r), 0.0);
  const double* u = u_basis.data();
  for (std::size_t j = 0; j + 1 < p.begin.size(); ++j) {
    if (p.begin[j] == p.begin[j + 1]) continue;
    std::fill(w.begin(), w.end(), 0.0);
    for (std::size_t e = p.begin[j]; e < p.begin[j + 1]; ++e) {
      const double* row = u + p.entries[e].second * r;
      const double v = z[Eigen::Index(p.entries[e].first)];
      for (Eigen::Index k = 0; k < r; ++k) w[std::size_t(k)] += row[k] * v;
    }
    for (std::size_t e = p.begin[j]; e < p.begin[j + 1]; ++e) {
      const double* row = u + p.entries[e].second * r;
      double dot = 0.0;
      for (Eigen::Index k = 0; k < r; ++k) dot += row[k] * w[std::size_t(k)];
      out[Eigen::Index(p.entries[e].first)] -= dot;
    }
  }
  return out;
}

// The right-hand side: b_u = sum_j U[row_j(u)] . (U^T h_j^known), h^known the matrix with its unknown
// entries set to 0.
Eigen::VectorXd right_hand_side(const Placement& p, const RowMatrix& u_basis, const Eigen::MatrixXd& h_known) {
  const Eigen::MatrixXd projected = u_basis.transpose() * h_known;  // r x columns
  Eigen::VectorXd b = Eigen::VectorXd::Zero(Eigen::Index(p.count.size()));
  for (std::size_t j = 0; j + 1 < p.begin.size(); ++j)
    for (std::size_t e = p.begin[j]; e < p.begin[j + 1]; ++e)
      b[Eigen::Index(p.entries[e].first)] += u_basis.row(p.entries[e].second).dot(projected.col(Eigen::Index(j)));
  return b;
}

// Conjugate gradients on A x = b from x (a few dozen steps: A is well conditioned when the rank is
// low against the known data, and the outer iteration re-solves anyway).
void conjugate_gradients(const Placement& p, const RowMatrix& u_basis, const Eigen::VectorXd& b,
                         Eigen::VectorXd& x, std::size_t max_steps, double tolerance) {
  Eigen::VectorXd r = b - apply_normal(p, u_basis, x), d = r;
  double rr = r.squaredNorm();
  const double stop = tolerance * tolerance * std::max(b.squaredNorm(), 1e-300);
  for (std::size_t step = 0; step < max_steps && rr > stop; ++step) {
    const Eigen::VectorXd ad = apply_normal(p, u_basis, d);
    const double dad = d.dot(ad);
    if (!(dad > 0.0)) break;
    const double alpha = rr / dad;
    x += alpha * d;
    r -= alpha * ad;
    const double rr_next = r.squaredNorm();
    d = r + (rr_next / rr) * d;
    rr = rr_next;
  }
}

}  // namespace

SsaResult ssa_complete(const Eigen::MatrixXd& start, const SsaMask& known, const SsaOptions& options) {
  SsaResult result{start, 0, false};
  const Eigen::Index n = start.rows(), window = Eigen::Index(options.window_frames);
  if (known.all()) return result.converged = true, result;
  if (window < 2 || window >= n || options.rank < 1 || options.column_stride < 1) return result;
  const std::vector<Eigen::Index> starts = window_starts(n, window, Eigen::Index(options.column_stride));
  std::vector<Unknown> unknowns;
  for (Eigen::Index c = 0; c < known.cols(); ++c)
    for (Eigen::Index f = 0; f < n; ++f)
      if (!known(f, c)) unknowns.push_back({f, c});
  const Placement placement = place(unknowns, window, starts);
  const Eigen::Index rows = window * start.cols(), cols = Eigen::Index(starts.size());
  const Eigen::Index rank = std::min<Eigen::Index>(Eigen::Index(options.rank), std::min(rows, cols));
  const Eigen::Index width = std::min<Eigen::Index>(rank + k_oversample, std::min(rows, cols));
  const Eigen::RowVectorXd mean = start.colwise().mean();
  Eigen::MatrixXd y = start.rowwise() - mean;
  const double scale = std::max(std::sqrt(y.squaredNorm() / double(y.size())), 1e-300);
  Eigen::VectorXd x(Eigen::Index(unknowns.size()));
  for (std::size_t u = 0; u < unknowns.size(); ++u) x[Eigen::Index(u)] = y(unknowns[u].frame, unknowns[u].channel);
  // The trajectory matrix of the known entries (unknown ones 0) is fixed; the whole matrix is it
  // plus the unknowns scattered to their places.
  for (const Unknown& u : unknowns) y(u.frame, u.channel) = 0.0;
  Eigen::MatrixXd h_known, h, q = random_start(rows, width, options.seed);
  embed(y, window, starts, h_known);
  for (std::size_t it = 0; it < options.max_iterations; ++it) {
    h = h_known;
    for (std::size_t j = 0; j < starts.size(); ++j)
      for (std::size_t e = placement.begin[j]; e < placement.begin[j + 1]; ++e)
        h(placement.entries[e].second, Eigen::Index(j)) = x[Eigen::Index(placement.entries[e].first)];
    const RowMatrix u_basis = leading_subspace(h, rank, it == 0 ? k_cold_power_steps : options.power_steps, q);
    const Eigen::VectorXd b = right_hand_side(placement, u_basis, h_known);
    const Eigen::VectorXd before = x;
    conjugate_gradients(placement, u_basis, b, x, options.solver_steps, 1e-10);
    result.iterations = it + 1;
    if ((x - before).cwiseAbs().maxCoeff() <= options.tolerance * scale) {
      result.converged = true;
      break;
    }
  }
  for (std::size_t u = 0; u < unknowns.size(); ++u) y(unknowns[u].frame, unknowns[u].channel) = x[Eigen::Index(u)];
  result.series = known.select(start, Eigen::MatrixXd(y.rowwise() + mean));
  return result;
}

}  // namespace papilio::fill

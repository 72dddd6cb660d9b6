// fitting/gap_filling.cpp: natural cubic splines across short gaps.
#include "fitting/gap_filling.h"

#include <vector>

#include "schema/error.h"

namespace prosodb::fitting {

namespace {

// Natural cubic spline through (x[i], y[i]), x increasing, evaluated at t.
class NaturalSpline {
public:
    NaturalSpline(std::vector<double> x, std::vector<double> y)
        : m_x(std::move(x)), m_y(std::move(y)), m_m(m_x.size(), 0.0) {
        const std::size_t n = m_x.size();
        if (n < 3) return;
        // Tridiagonal system for the second derivatives, with m[0] = m[n-1] = 0.
        std::vector<double> c(n, 0.0), d(n, 0.0);
        for (std::size_t i = 1; i + 1 < n; ++i) {
            const double h0 = m_x[i] - m_x[i - 1], h1 = m_x[i + 1] - m_x[i];
            const double a = h0, b = 2 * (h0 + h1), cc = h1;
            const double r = 6 * ((m_y[i + 1] - m_y[i]) / h1 - (m_y[i] - m_y[i - 1]) / h0);
            const double denom = b - a * c[i - 1];
            c[i] = cc / denom;
            d[i] = (r - a * d[i - 1]) / denom;
        }
        for (std::size_t i = n - 2; i >= 1; --i) {
            m_m[i] = d[i] - c[i] * m_m[i + 1];
            if (i == 1) break;
        }
    }

    double operator()(double t) const {
        std::size_t i = 0;
        while (i + 2 < m_x.size() && t > m_x[i + 1]) ++i;
        const double h = m_x[i + 1] - m_x[i];
        const double a = (m_x[i + 1] - t) / h, b = (t - m_x[i]) / h;
        return a * m_y[i] + b * m_y[i + 1] +
               ((a * a * a - a) * m_m[i] + (b * b * b - b) * m_m[i + 1]) * h * h / 6.0;
    }

private:
    std::vector<double> m_x, m_y, m_m;
};

}  // namespace

std::int64_t fillGaps(schema::MocapTake& take, int maxFrames, int context) {
    if (maxFrames < 0 || context < 2)
        throw schema::Error(schema::ErrorKind::kInvalidArgument, "fill gaps",
                            "needs a gap length ≥ 0 and a context ≥ 2 frames");
    const std::size_t m = take.markerCount();
    const auto frames = static_cast<std::size_t>(take.frames);
    std::int64_t filled = 0;
    const auto valid = [&](std::size_t f, std::size_t j) { return take.valid[f * m + j] != 0; };
    for (std::size_t j = 0; j < m; ++j) {
        std::size_t f = 0;
        while (f < frames) {
            if (valid(f, j)) {
                ++f;
                continue;
            }
            const std::size_t start = f;
            while (f < frames && !valid(f, j)) ++f;
            const std::size_t end = f;  // First valid frame after the gap, or frames.
            if (start == 0 || end == frames || end - start > static_cast<std::size_t>(maxFrames))
                continue;
            std::vector<std::size_t> knots;
            for (std::size_t g = start;
                 g-- > 0 && knots.size() < static_cast<std::size_t>(context);) {
                if (valid(g, j))
                    knots.insert(knots.begin(), g);
                else
                    break;  // Only the run touching the gap, so that one spline spans one gap.
            }
            const std::size_t before = knots.size();
            for (std::size_t g = end;
                 g < frames && knots.size() - before < static_cast<std::size_t>(context) &&
                 valid(g, j);
                 ++g) {
                knots.push_back(g);
            }
            for (int k = 0; k < 3; ++k) {
                std::vector<double> x, y;
                for (std::size_t g : knots) {
                    x.push_back(static_cast<double>(g));
                    y.push_back(take.positions[(g * m + j) * 3 + static_cast<std::size_t>(k)]);
                }
                const NaturalSpline spline(std::move(x), std::move(y));
                for (std::size_t g = start; g < end; ++g) {
                    take.positions[(g * m + j) * 3 + static_cast<std::size_t>(k)] =
                        static_cast<float>(spline(static_cast<double>(g)));
                }
            }
            for (std::size_t g = start; g < end; ++g) take.valid[g * m + j] = 1;
            filled += static_cast<std::int64_t>(end - start);
        }
    }
    return filled;
}

}  // namespace prosodb::fitting

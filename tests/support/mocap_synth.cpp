// tests/support/mocap_synth.cpp: head motion by Rodrigues rotations of sine-driven angles.
#include "tests/support/mocap_synth.h"

#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include <fmt/format.h>

namespace prosodb::testing {

namespace {

using Vec = std::array<double, 3>;
using Mat = std::array<double, 9>;

Mat rotation(double ax, double ay, double az) {
    const double cx = std::cos(ax), sx = std::sin(ax), cy = std::cos(ay), sy = std::sin(ay),
                 cz = std::cos(az), sz = std::sin(az);
    // Rz * Ry * Rx.
    return {cz * cy,
            cz * sy * sx - sz * cx,
            cz * sy * cx + sz * sx,
            sz * cy,
            sz * sy * sx + cz * cx,
            sz * sy * cx - cz * sx,
            -sy,
            cy * sx,
            cy * cx};
}

}  // namespace

SyntheticTake makeSyntheticTake(const SyntheticTakeOptions& o) {
    SyntheticTake s;
    s.jig = {"jig1:LOH", "jig1:LIH", "jig1:RMH", "jig1:ROH", "jig1:UPV", "jig1:MIDV", "jig1:LOWV"};
    const std::vector<Vec> jig = {{-80, 60, 20}, {-40, 70, 40}, {0, 80, 50}, {80, 60, 20},
                                  {0, 110, 60},  {0, 40, 90},   {0, -10, 95}};
    std::vector<Vec> face;
    for (int i = 0; i < o.faceMarkers; ++i) {
        s.face.push_back(fmt::format("sk:F{}", i + 1));
        const double a = 2 * std::numbers::pi * i / o.faceMarkers;
        face.push_back({30 * std::cos(a), -60 + 15 * std::sin(a), 85.0});
    }
    s.object = {"obj:A", "obj:B", "obj:C", "obj:D"};
    const std::vector<Vec> object = {{300, 0, 0}, {360, 0, 10}, {300, 50, 0}, {330, 20, 70}};
    schema::MocapTake& t = s.take;
    t.name = "synthetic";
    t.frameRate = o.rateHz;
    t.frames = o.frames;
    for (const auto* names : {&s.jig, &s.face, &s.object})
        t.markerNames.insert(t.markerNames.end(), names->begin(), names->end());
    const std::size_t m = t.markerNames.size();
    t.positions.resize(static_cast<std::size_t>(o.frames) * m * 3);
    t.valid.assign(static_cast<std::size_t>(o.frames) * m, 1);
    s.headFixed.resize(t.positions.size());
    std::mt19937 random(o.seed);
    std::normal_distribution<double> noise(0.0, o.noiseMm);
    const double rot = o.maxRotationDeg * std::numbers::pi / 180.0;
    for (long f = 0; f < o.frames; ++f) {
        const double time = f / o.rateHz;
        const double w = 2 * std::numbers::pi * time;
        const Mat r =
            rotation(rot * std::sin(0.31 * w), rot * std::sin(0.17 * w), rot * std::sin(0.23 * w));
        const Vec tr = {o.maxTranslationMm * std::sin(0.11 * w),
                        o.maxTranslationMm * std::sin(0.19 * w),
                        o.maxTranslationMm * std::sin(0.07 * w)};
        std::size_t j = 0;
        const auto put = [&](const Vec& head, bool onHead) {
            const std::size_t i = (static_cast<std::size_t>(f) * m + j) * 3;
            for (std::size_t k = 0; k < 3; ++k) {
                const double lab = onHead ? r[k * 3] * head[0] + r[k * 3 + 1] * head[1] +
                                                r[k * 3 + 2] * head[2] + tr[k]
                                          : head[k];
                s.headFixed[i + k] = static_cast<float>(head[k]);
                t.positions[i + k] = static_cast<float>(lab + noise(random));
            }
            ++j;
        };
        for (const Vec& p : jig) put(p, true);
        for (std::size_t i = 0; i < face.size(); ++i) {
            const double hz = 2.0 + 4.0 * static_cast<double>(i) / static_cast<double>(face.size());
            Vec p = face[i];
            p[1] += 5.0 * std::sin(2 * std::numbers::pi * hz * time);
            p[2] += 2.0 * std::sin(2 * std::numbers::pi * 0.5 * hz * time);
            put(p, true);
        }
        for (const Vec& p : object) put(p, false);
    }
    return s;
}

}  // namespace prosodb::testing

// fitting/coarticulation.cpp: the dominance blend, in the log domain.
#include "fitting/coarticulation.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "schema/error.h"

namespace prosodb::fitting {

namespace {

constexpr double kSkipLog =
    40.0;  // Dominances this far (in log) below the weakest alpha are skipped.

[[noreturn]] void fail(const std::string& what) {
    throw schema::Error(schema::ErrorKind::kInvalidArgument, "viseme table", what);
}

void checkViseme(const Viseme& v, const std::string& name) {
    const auto& names = rigParameterNames();
    for (std::size_t p = 0; p < v.target.size(); ++p) {
        if (!std::isfinite(v.target[p]))
            fail(fmt::format("{} {}: the target is not a finite number", name, names[p]));
        const Dominance& d = v.dominance[p];
        if (!(std::isfinite(d.alpha) && d.alpha > 0))
            fail(fmt::format("{} {}: alpha must be a positive number (got {})", name, names[p],
                             d.alpha));
        if (!(std::isfinite(d.thetaBefore) && d.thetaBefore > 0) ||
            !(std::isfinite(d.thetaAfter) && d.thetaAfter > 0))
            fail(fmt::format("{} {}: theta must be positive (got {} before, {} after)", name,
                             names[p], d.thetaBefore, d.thetaAfter));
        if (!(d.exponent > 0 && d.exponent <= 4))
            fail(fmt::format("{} {}: the exponent must be in (0, 4] (got {})", name, names[p],
                             d.exponent));
    }
}

std::string describe(const PhoneSegment& s, std::size_t index) {
    return fmt::format("segment {} \"{}\" ({:.4f}-{:.4f} s)", index + 1, s.label, s.start, s.end);
}

double centre(const PhoneSegment& s) {
    return 0.5 * (s.start + s.end);
}

}  // namespace

void validateVisemeTable(const VisemeTable& table) {
    checkViseme(table.rest, "rest");
    for (const auto& [name, viseme] : table.phonemes) {
        if (name.empty()) fail("a phoneme has an empty name");
        checkViseme(viseme, name);
    }
    for (std::size_t i = 0; i < table.stressScale.size(); ++i)
        if (!(std::isfinite(table.stressScale[i]) && table.stressScale[i] >= 0))
            fail(fmt::format("stress {}: the scale must be a finite number >= 0", i));
    if (!(std::isfinite(table.unmarkedStress) && table.unmarkedStress >= 0))
        fail("unmarked stress: the scale must be a finite number >= 0");
    for (const auto& [name, scale] : table.conditionScale)
        if (!(std::isfinite(scale) && scale >= 0))
            fail(fmt::format("condition {}: the scale must be a finite number >= 0", name));
}

PhoneSegment phoneSegment(std::string_view label, double start, double end) {
    while (!label.empty() && std::isspace(static_cast<unsigned char>(label.front())))
        label.remove_prefix(1);
    while (!label.empty() && std::isspace(static_cast<unsigned char>(label.back())))
        label.remove_suffix(1);
    PhoneSegment s;
    s.start = start;
    s.end = end;
    if (label.size() >= 2 && label.back() >= '0' && label.back() <= '2' &&
        std::isalpha(static_cast<unsigned char>(label[label.size() - 2]))) {
        s.stress = label.back() - '0';
        label.remove_suffix(1);
    }
    s.label = std::string(label);
    return s;
}

Coarticulation::Coarticulation(VisemeTable table) : m_table(std::move(table)) {
    validateVisemeTable(m_table);
    double minAlpha = std::numeric_limits<double>::infinity();
    const auto visit = [&](const auto& f) {
        f(m_table.rest);
        for (const auto& entry : m_table.phonemes) f(entry.second);
    };
    visit([&](const Viseme& v) {
        for (const Dominance& d : v.dominance) minAlpha = std::min(minAlpha, d.alpha);
    });
    visit([&](const Viseme& v) {
        for (const Dominance& d : v.dominance) {
            const double budget = kSkipLog + std::log(d.alpha / minAlpha);
            const double theta = std::min(d.thetaBefore, d.thetaAfter);
            m_horizon = std::max(m_horizon, std::pow(budget / theta, 1.0 / d.exponent));
        }
    });
}

const Viseme* Coarticulation::find(std::string_view phoneme) const {
    if (phoneme.empty() || std::find(m_table.silenceLabels.begin(), m_table.silenceLabels.end(),
                                     phoneme) != m_table.silenceLabels.end())
        return &m_table.rest;
    auto it = m_table.phonemes.find(phoneme);
    return it == m_table.phonemes.end() ? nullptr : &it->second;
}

std::vector<RigParameters> Coarticulation::scaledTargets(const std::vector<PhoneSegment>& segments,
                                                         double conditionScale) const {
    if (!(std::isfinite(conditionScale) && conditionScale >= 0))
        throw schema::Error(schema::ErrorKind::kInvalidArgument, "coarticulation",
                            fmt::format("the condition scale must be a finite number >= 0 (got {})",
                                        conditionScale));
    std::vector<RigParameters> targets;
    targets.reserve(segments.size());
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const PhoneSegment& s = segments[i];
        const auto bad = [&](const std::string& what) {
            return schema::Error(schema::ErrorKind::kInvalidArgument, "coarticulation",
                                 describe(s, i) + ": " + what);
        };
        if (!std::isfinite(s.start) || !std::isfinite(s.end)) throw bad("its times are not finite");
        if (!(s.end > s.start)) throw bad("it does not end after it starts");
        if (i > 0 && s.start < segments[i - 1].end - 1e-6)
            throw bad(fmt::format("it starts before the previous segment ends ({:.4f} s)",
                                  segments[i - 1].end));
        const Viseme* v = find(s.label);
        if (!v) throw bad("no viseme for this phoneme in the table");
        double stress = m_table.unmarkedStress;
        if (s.stress >= 0 && s.stress <= 2)
            stress = m_table.stressScale[static_cast<std::size_t>(s.stress)];
        const double scale = v == &m_table.rest ? 1.0 : stress * conditionScale;
        RigParameters t;
        for (std::size_t p = 0; p < t.size(); ++p)
            t[p] = m_table.rest.target[p] + scale * (v->target[p] - m_table.rest.target[p]);
        targets.push_back(t);
    }
    return targets;
}

RigParameters Coarticulation::valueAt(const std::vector<PhoneSegment>& segments,
                                      const std::vector<RigParameters>& targets,
                                      double t) const {
    RigParameters out{};
    if (segments.empty()) return m_table.rest.target;
    // The segment at t (or the nearest one) and the window of centres within the horizon.
    const auto at = std::partition_point(segments.begin(), segments.end(),
                                         [&](const PhoneSegment& s) { return s.end <= t; });
    const std::size_t here =
        std::min<std::size_t>(static_cast<std::size_t>(at - segments.begin()), segments.size() - 1);
    std::size_t first = here > 0 ? here - 1 : 0;
    std::size_t last = std::min(here + 1, segments.size() - 1);
    while (first > 0 && t - centre(segments[first - 1]) <= m_horizon) --first;
    while (last + 1 < segments.size() && centre(segments[last + 1]) - t <= m_horizon) ++last;

    std::array<double, kRigParameters> maxLog;
    maxLog.fill(-std::numeric_limits<double>::infinity());
    thread_local std::vector<std::array<double, kRigParameters>> logs;
    logs.resize(last - first + 1);
    for (std::size_t i = first; i <= last; ++i) {
        const Viseme& v = *find(segments[i].label);
        const double tau = centre(segments[i]) - t;  // > 0 while the centre is ahead.
        const double distance = std::abs(tau);
        for (std::size_t p = 0; p < out.size(); ++p) {
            const Dominance& d = v.dominance[p];
            const double theta = tau >= 0 ? d.thetaBefore : d.thetaAfter;
            const double power = d.exponent == 1.0 ? distance : std::pow(distance, d.exponent);
            const double l = std::log(d.alpha) - theta * power;
            logs[i - first][p] = l;
            maxLog[p] = std::max(maxLog[p], l);
        }
    }
    for (std::size_t p = 0; p < out.size(); ++p) {
        double sum = 0, weighted = 0;
        for (std::size_t i = first; i <= last; ++i) {
            const double w = std::exp(logs[i - first][p] - maxLog[p]);
            sum += w;
            weighted += w * targets[i][p];
        }
        out[p] = weighted / sum;
    }
    return out;
}

Trajectory Coarticulation::trajectory(const std::vector<PhoneSegment>& segments,
                                      const CoarticulationOptions& options) const {
    if (segments.empty())
        throw schema::Error(schema::ErrorKind::kInvalidArgument, "coarticulation", "no segments");
    if (!(std::isfinite(options.frameRate) && options.frameRate > 0))
        throw schema::Error(
            schema::ErrorKind::kInvalidArgument, "coarticulation",
            fmt::format("the frame rate must be positive (got {})", options.frameRate));
    const std::vector<RigParameters> targets = scaledTargets(segments, options.conditionScale);
    Trajectory out;
    out.startTime = segments.front().start;
    out.frameRate = options.frameRate;
    const double span = (segments.back().end - out.startTime) * options.frameRate;
    if (span > 1e8)
        throw schema::Error(schema::ErrorKind::kInvalidArgument, "coarticulation",
                            fmt::format("{:.0f} frames is more than 100 million", span));
    const auto frames = static_cast<std::size_t>(std::floor(span + 1e-9)) + 1;
    out.values.reserve(frames);
    for (std::size_t f = 0; f < frames; ++f)
        out.values.push_back(valueAt(segments, targets, out.time(f)));
    return out;
}

}  // namespace prosodb::fitting

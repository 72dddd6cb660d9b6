// app/pipeline/synth_mocap.cpp: the synthesiser: trajectories, rendering, head motion, reference
// object, noise, dropouts.
#include "app/pipeline/synth_mocap.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "importers/c3d_writer.h"
#include "schema/error.h"

namespace prosodb::pipeline {

namespace {

constexpr double kPi = 3.141592653589793;
constexpr double kRampSeconds =
    0.5;  // Head motion fades in over this time after the neutral stretch.
constexpr double kRestTolerance = 0.005;  // Parameter units: a frame this close to rest is neutral.

[[noreturn]] void badOption(const std::string& name, double value, const std::string& range) {
    throw schema::Error(schema::ErrorKind::kInvalidArgument, "synth-mocap",
                        fmt::format("{} {} is outside {}", name, value, range));
}

void checkOptions(const SynthMocapOptions& o) {
    if (!(o.frameRate >= 1 && o.frameRate <= 10000))
        badOption("frame rate", o.frameRate, "1-10000 Hz");
    if (!(o.noiseMm >= 0 && o.noiseMm <= 100)) badOption("noise", o.noiseMm, "0-100 mm");
    if (!(o.dropoutRate >= 0 && o.dropoutRate <= 100))
        badOption("dropout rate", o.dropoutRate, "0-100 bursts per second");
    if (!(o.dropoutFrames >= 1 && o.dropoutFrames <= 1e6))
        badOption("dropout length", o.dropoutFrames, "1-1000000 frames");
    if (!(o.headRotationDeg >= 0 && o.headRotationDeg <= 30))
        badOption("head rotation", o.headRotationDeg, "0-30 degrees");
    if (!(o.headTranslationMm >= 0 && o.headTranslationMm <= 100))
        badOption("head translation", o.headTranslationMm, "0-100 mm");
}

// A smooth random signal in [−1, 1]: the mean of two sines of 0.1-0.6 Hz.
struct Wobble {
    double f1, f2, p1, p2;
    double at(double t) const {
        return 0.5 * (std::sin(2 * kPi * f1 * t + p1) + std::sin(2 * kPi * f2 * t + p2));
    }
};

Wobble wobble(std::mt19937_64& random) {
    std::uniform_real_distribution<double> frequency(0.1, 0.6), phase(0.0, 2 * kPi);
    Wobble w{};
    w.f1 = frequency(random);
    w.f2 = frequency(random);
    w.p1 = phase(random);
    w.p2 = phase(random);
    return w;
}

bool neverDrops(const std::string& name) {
    return name.rfind("jig", 0) == 0 || name.rfind("obj:", 0) == 0;
}

// The still rigid object beside the speaker's left cheek, lab frame (mm): four
// non-coplanar markers, tens of millimetres apart, as a small cube corner would give.
const std::array<std::pair<const char*, Eigen::Vector3d>, 4>& objectMarkers() {
    static const std::array<std::pair<const char*, Eigen::Vector3d>, 4> markers{{
        {"obj:A", {120, -40, 30}},
        {"obj:B", {165, -40, 30}},
        {"obj:C", {120, 5, 30}},
        {"obj:D", {120, -40, 75}},
    }};
    return markers;
}

}  // namespace

double conditionScale(const fitting::VisemeTable& table, const std::string& condition) {
    auto it = table.conditionScale.find(condition);
    if (it != table.conditionScale.end()) return it->second;
    std::string known;
    for (const auto& entry : table.conditionScale)
        known += (known.empty() ? "" : ", ") + entry.first;
    throw schema::Error(
        schema::ErrorKind::kInvalidArgument, "synth-mocap",
        fmt::format("unknown condition \"{}\" (the viseme targets know: {})", condition, known));
}

schema::ParamTrajectory synthesiseParameters(const fitting::FaceRig& rig,
                                             const fitting::Coarticulation& model,
                                             const std::vector<fitting::PhoneSegment>& segments,
                                             double scale,
                                             double frameRate) {
    fitting::CoarticulationOptions options;
    options.frameRate = frameRate;
    options.conditionScale = scale;
    const fitting::Trajectory t = model.trajectory(segments, options);
    schema::ParamTrajectory out;
    out.times.reserve(t.values.size());
    out.values.reserve(t.values.size());
    for (std::size_t f = 0; f < t.values.size(); ++f) {
        out.times.push_back(t.time(f));
        out.values.push_back(rig.clamp(t.values[f]));
    }
    return out;
}

SynthMocap synthesiseMocap(const fitting::FaceRig& rig,
                           const fitting::Coarticulation& model,
                           const std::vector<fitting::PhoneSegment>& segments,
                           const SynthMocapOptions& o) {
    checkOptions(o);
    SynthMocap out;
    out.conditionScale = conditionScale(model.table(), o.condition);
    out.truth = synthesiseParameters(rig, model, segments, out.conditionScale, o.frameRate);
    const std::size_t frames = out.truth.times.size();
    const double start = out.truth.times.front();

    // The neutral stretch: leading frames before the first phoneme whose parameters all lie
    // within kRestTolerance of rest (the coming phoneme's anticipation ends it early).
    double firstSpeech = segments.back().end;
    for (const auto& s : segments)
        if (model.find(s.label) != &model.table().rest) {
            firstSpeech = s.start;
            break;
        }
    const fitting::RigParameters rest = rig.clamp(model.table().rest.target);
    while (out.neutralFrames < static_cast<std::int64_t>(frames)) {
        const auto f = static_cast<std::size_t>(out.neutralFrames);
        if (out.truth.times[f] >= firstSpeech) break;
        bool still = true;
        for (std::size_t j = 0; j < rest.size(); ++j)
            still = still && std::abs(out.truth.values[f][j] - rest[j]) <= kRestTolerance;
        if (!still) break;
        ++out.neutralFrames;
    }

    const std::vector<std::string>& rigNames = rig.markerNames();
    const std::size_t rigMarkers = rig.markerCount();
    schema::MocapTake& take = out.take;
    take.name = "synthetic";
    take.frameRate = o.frameRate;
    take.frames = static_cast<std::int64_t>(frames);
    take.audioOffset = start;
    take.markerNames = rigNames;
    if (o.referenceObject)
        for (const auto& [name, position] : objectMarkers()) {
            take.markerNames.emplace_back(name);
            out.objectMarkers.emplace_back(name);
        }
    const std::size_t m = take.markerCount();
    take.positions.resize(frames * m * 3);
    take.valid.assign(frames * m, 1);

    std::mt19937_64 random(o.seed);
    std::array<Wobble, 6> head;
    for (Wobble& w : head) w = wobble(random);
    const Eigen::Vector3d neck(
        0, -70, -80);  // Rotation centre, head frame (mm): about the upper cervical spine.
    std::normal_distribution<double> gauss(0.0, 1.0);
    Eigen::VectorXd p;
    for (std::size_t f = 0; f < frames; ++f) {
        const double t = static_cast<double>(f) / o.frameRate;  // From the take's start.
        const double since = t - static_cast<double>(out.neutralFrames) / o.frameRate;
        const double ramp =
            since <= 0
                ? 0.0
                : (since >= kRampSeconds ? 1.0 : 0.5 * (1 - std::cos(kPi * since / kRampSeconds)));
        const double angle = ramp * o.headRotationDeg * kPi / 180;
        const Eigen::Matrix3d rotation =
            (Eigen::AngleAxisd(angle * head[0].at(since), Eigen::Vector3d::UnitX()) *
             Eigen::AngleAxisd(angle * head[1].at(since), Eigen::Vector3d::UnitY()) *
             Eigen::AngleAxisd(angle * head[2].at(since), Eigen::Vector3d::UnitZ()))
                .toRotationMatrix();
        const Eigen::Vector3d shift =
            ramp * o.headTranslationMm *
            Eigen::Vector3d(head[3].at(since), head[4].at(since), head[5].at(since));
        rig.evaluate(out.truth.values[f], p);
        float* row = take.positions.data() + f * m * 3;
        for (std::size_t i = 0; i < rigMarkers; ++i) {
            const Eigen::Vector3d lab =
                rotation * (p.segment<3>(static_cast<Eigen::Index>(3 * i)) - neck) + neck + shift;
            for (int a = 0; a < 3; ++a)
                row[3 * i + static_cast<std::size_t>(a)] =
                    static_cast<float>(lab[a] + o.noiseMm * gauss(random));
        }
        for (std::size_t j = 0; j < out.objectMarkers.size(); ++j) {
            const Eigen::Vector3d& still = objectMarkers()[j].second;
            for (int a = 0; a < 3; ++a)
                row[3 * (rigMarkers + j) + static_cast<std::size_t>(a)] =
                    static_cast<float>(still[a] + o.noiseMm * gauss(random));
        }
    }

    const double seconds =
        static_cast<double>(frames - static_cast<std::size_t>(out.neutralFrames)) / o.frameRate;
    if (o.dropoutRate > 0 && seconds > 0) {
        std::poisson_distribution<int> bursts(o.dropoutRate * seconds);
        const auto shortest = std::max<long>(1, std::lround(o.dropoutFrames / 2));
        std::uniform_int_distribution<long> length(
            shortest, std::max(shortest, std::lround(1.5 * o.dropoutFrames)));
        std::uniform_int_distribution<long> begin(out.neutralFrames, static_cast<long>(frames) - 1);
        for (std::size_t i = 0; i < m; ++i) {
            if (neverDrops(take.markerNames[i])) continue;
            for (int b = bursts(random); b > 0; --b) {
                const long first = begin(random), n = length(random);
                for (long f = first; f < std::min(static_cast<long>(frames), first + n); ++f) {
                    const std::size_t s = static_cast<std::size_t>(f) * m + i;
                    take.valid[s] = 0;
                    std::fill_n(take.positions.begin() + static_cast<std::ptrdiff_t>(3 * s), 3,
                                0.0f);
                }
            }
        }
    }
    out.description =
        fmt::format("{}: prosodb synth-mocap, rig {}, condition {} (x{}), noise {} mm, seed {}",
                    analysis::kSyntheticMark, rig.definition().name, o.condition,
                    out.conditionScale, o.noiseMm, o.seed);
    return out;
}

void writeSyntheticC3d(const std::filesystem::path& file, const SynthMocap& synth) {
    const schema::MocapTake& take = synth.take;
    const std::size_t samples = static_cast<std::size_t>(take.frames) * take.markerCount();
    importers::C3dData data;
    data.frameRate = take.frameRate;
    data.frames = take.frames;
    data.labels = take.markerNames;
    data.descriptions.assign(take.markerCount(), synth.description.substr(0, 255));
    data.positions = take.positions;
    data.valid = take.valid;
    data.residuals.assign(samples, 0.0f);
    data.cameraMasks.assign(samples, 0);
    for (std::size_t s = 0; s < samples; ++s)
        if (!take.valid[s]) data.residuals[s] = -1.0f;
    importers::writeC3d(file, data);
}

std::optional<std::string> syntheticNote(const importers::C3dData& data) {
    for (const std::string& d : data.descriptions)
        if (d.rfind(analysis::kSyntheticMark, 0) == 0) return d;
    return std::nullopt;
}

}  // namespace prosodb::pipeline

// app/cli/fit_command.cpp: `prosodb fit`, the inverse mapping from markers to the rig's 19
// parameters (a stored take or a file).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "app/pipeline/fit_take.h"
#include "app/pipeline/import_mocap.h"
#include "app/pipeline/rig_lookup.h"
#include "db/corpus.h"
#include "db/take_store.h"
#include "fitting/head_alignment.h"
#include "fitting/noise_estimate.h"
#include "fitting/rigid_tracker.h"
#include "importers/params_csv.h"
#include "schema/error.h"

namespace prosodb::cli {

namespace {

using nlohmann::json;

struct FitCliOptions {
    std::string corpus;
    schema::RowId take = 0;
    std::string mocap;
    std::string output;
    std::string rig = "default";
    pipeline::FitOptions fit;
    std::vector<std::int64_t> calibrate;
    std::vector<std::string> landmarks;
    std::vector<std::string> reference;
    double noise = -1;
    bool frames = false;
    Format format = Format::kTable;
};

double median(std::vector<double> v) {
    std::erase_if(v, [](double x) { return !std::isfinite(x); });
    if (v.empty()) return std::nan("");
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
}

json summarise(const pipeline::TakeFitResult& r, double seconds) {
    const fitting::TakeFit& fit = r.fit;
    json stages = json::array();
    for (int s = 0; s < fit.stages; ++s) {
        std::vector<double> e;
        for (std::int64_t f = 0; f < fit.frames; ++f) e.push_back(fit.error(f, s));
        double sum = 0;
        std::size_t n = 0;
        for (double x : e)
            if (std::isfinite(x)) sum += x, ++n;
        stages.push_back({{"stage", fit.stageNames[static_cast<std::size_t>(s)]},
                          {"mean_error_mm", n ? json(sum / static_cast<double>(n)) : json(nullptr)},
                          {"median_error_mm", n ? json(median(e)) : json(nullptr)}});
    }
    std::array<std::int64_t, 5> outcomes{};
    for (fitting::FitOutcome o : fit.outcomes) ++outcomes[static_cast<std::size_t>(o)];
    json out = {
        {"rig", r.rig.name},
        {"frames", fit.frames},
        {"matched_markers", r.matchedMarkers},
        {"stages", stages},
        {"converged", outcomes[0]},
        {"max_iterations", outcomes[1]},
        {"no_markers", outcomes[2]},
        {"stalled", outcomes[3]},
        {"iterations", fit.iterations},
        {"restarts", fit.restarts},
        {"seconds", seconds},
        {"frames_per_second", seconds > 0 ? static_cast<double>(fit.frames) / seconds : 0.0}};
    if (r.noiseMm) out["noise_mm"] = *r.noiseMm;
    if (r.noiseFloorMm) out["noise_floor_mm"] = *r.noiseFloorMm;
    const json settings = json::parse(r.settingsJson, nullptr, false);
    if (settings.is_object() && settings.contains("head_pose_correction")) {
        const json& pose = settings["head_pose_correction"];
        out["head_pose_frames"] = pose.value("frames", 0);
        out["head_pose_rms_rotation_deg"] = pose.value("rms_rotation_deg", 0.0);
        out["head_pose_rms_translation_mm"] = pose.value("rms_translation_mm", 0.0);
    }
    if (r.calibration) {
        out["calibration_landmarks"] = r.calibration->landmarkCount;
        out["calibration_landmark_rms_mm"] = r.calibration->landmarkRmsMm;
        out["calibration_scale"] = r.calibration->scale;
    }
    return out;
}

void printSummary(const json& summary, Format format) {
    if (format == Format::kJson) {
        printJson(std::cout, summary);
        return;
    }
    Table table({"field", "value"});
    for (const auto& [key, value] : summary.items()) {
        if (key == "stages") {
            for (const auto& s : value)
                table.add({"error_mm " + s["stage"].get<std::string>(),
                           s["mean_error_mm"].is_null()
                               ? "-"
                               : fmt::format("mean {} median {}",
                                             formatNumber(s["mean_error_mm"].get<double>(), 4),
                                             formatNumber(s["median_error_mm"].get<double>(), 4))});
            continue;
        }
        table.add({key, value.is_string()           ? value.get<std::string>()
                        : value.is_number_integer() ? std::to_string(value.get<std::int64_t>())
                                                    : formatNumber(value.get<double>(), 5)});
    }
    table.print(std::cout);
}

void printFrames(const fitting::TakeFit& fit, double start, double rate) {
    std::vector<std::string> header{"frame", "time"};
    for (const std::string& s : fit.stageNames) header.push_back("error_" + s + "_mm");
    header.push_back("outcome");
    Table table(header, std::vector<bool>(header.size(), true));
    for (std::int64_t f = 0; f < fit.frames; ++f) {
        std::vector<std::string> row{std::to_string(f),
                                     formatNumber(start + static_cast<double>(f) / rate, 6)};
        for (int s = 0; s < fit.stages; ++s) {
            const double e = fit.error(f, s);
            row.push_back(std::isfinite(e) ? formatNumber(e, 4) : "-");
        }
        row.push_back(std::to_string(static_cast<int>(fit.outcomes[static_cast<std::size_t>(f)])));
        table.add(row);
    }
    table.print(std::cout);
}

void prepare(FitCliOptions& o) {
    if (!o.calibrate.empty()) {
        if (o.calibrate.size() != 2 || o.calibrate[0] < 0 || o.calibrate[1] <= o.calibrate[0])
            throw CLI::ValidationError("--calibrate",
                                       "expected START,END frames with 0 <= START < END");
        o.fit.calibrate = true;
        o.fit.calibrateStart = o.calibrate[0];
        o.fit.calibrateEnd = o.calibrate[1];
    }
    for (const std::string& l : o.landmarks) {
        const auto eq = l.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == l.size())
            throw CLI::ValidationError(
                "--landmark", "expected RIG=MARKER (a role such as nose_tip, or a rig marker)");
        o.fit.landmarks.emplace_back(l.substr(0, eq), l.substr(eq + 1));
    }
    if (!o.landmarks.empty() && !o.fit.calibrate)
        throw CLI::ValidationError("--landmark", "landmarks are used by --calibrate START,END");
    if (o.noise >= 0) o.fit.noiseMm = o.noise;
}

void runFile(FitCliOptions& o) {
    schema::MocapTake take = pipeline::readMocapFile(o.mocap);
    if (!o.reference.empty()) {
        fitting::RigidTrackOptions track;
        if (o.fit.calibrate) {
            track.neutralStart = o.fit.calibrateStart;
            track.neutralEnd = o.fit.calibrateEnd;
        }
        const fitting::RigidTrack head =
            fitting::trackRigid(take, fitting::markerIndices(take, o.reference), track);
        if (!o.fit.noiseMm) o.fit.noiseMm = fitting::estimateNoise(head).rms;
        take = fitting::applyHeadTrack(take, head);
    }
    const fitting::RigDefinition rig = pipeline::loadRig(o.rig);
    const auto begin = std::chrono::steady_clock::now();
    const pipeline::TakeFitResult r = pipeline::fitMocapTake(take, rig, o.fit);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    schema::ParamTrajectory trajectory;
    for (std::int64_t f = 0; f < r.fit.frames; ++f)
        trajectory.times.push_back(take.audioOffset + static_cast<double>(f) / take.frameRate);
    trajectory.values = r.fit.values;
    std::vector<importers::ExtraColumn> extra;
    for (int s = 0; s < r.fit.stages; ++s) {
        importers::ExtraColumn c{"error_" + r.fit.stageNames[static_cast<std::size_t>(s)] + "_mm",
                                 {}};
        for (std::int64_t f = 0; f < r.fit.frames; ++f) c.values.push_back(r.fit.error(f, s));
        extra.push_back(std::move(c));
    }
    importers::ExtraColumn outcome{"outcome", {}};
    for (fitting::FitOutcome v : r.fit.outcomes) outcome.values.push_back(static_cast<double>(v));
    extra.push_back(std::move(outcome));
    importers::writeParamsCsv(o.output, trajectory, extra);
    std::cerr << fmt::format(
        "fitted {} frames of {} with {} ({} markers matched); parameters in {}\n", r.fit.frames,
        o.mocap, o.fit.method, r.matchedMarkers, o.output);
    if (o.frames)
        printFrames(r.fit, take.audioOffset, take.frameRate);
    else
        printSummary(summarise(r, seconds), o.format);
}

void runCorpus(FitCliOptions& o) {
    db::Corpus corpus = db::Corpus::open(o.corpus);
    const auto begin = std::chrono::steady_clock::now();
    const pipeline::StoredFit stored = pipeline::fitStoredTake(corpus, o.take, o.rig, o.fit);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    std::cerr << fmt::format(
        "stored fit {} of take {} with rig {} (id {}); tracks param:OPEN_JAW ... fit:error_mm\n",
        stored.fit.id, o.take, stored.rig.name, stored.rig.id);
    if (o.frames) {
        const schema::MocapTake take = corpus.takes().get(o.take);
        printFrames(stored.result.fit, take.audioOffset, take.frameRate);
        return;
    }
    json summary = summarise(stored.result, seconds);
    summary["fit"] = stored.fit.id;
    summary["rig_id"] = stored.rig.id;
    printSummary(summary, o.format);
}

void addFitCommand(CLI::App& app) {
    auto o = std::make_shared<FitCliOptions>();
    CLI::App* command = app.add_subcommand("fit",
                                           "Fit the face rig's 19 parameters to a take frame by "
                                           "frame (projected Levenberg-Marquardt, or the "
                                           "thesis's grid search); store the fit and param:<NAME> "
                                           "tracks, or write a parameter CSV for a file");
    command->add_option("CORPUS", o->corpus, "Corpus file (with --take)");
    command->add_option("--take", o->take, "Id of the take to fit, usually a head-aligned one");
    command->add_option("--mocap", o->mocap,
                        "Fit a C3D or TRC file outside a corpus instead (needs -o)");
    command->add_option(
        "-o,--output", o->output,
        "Parameter CSV to write with --mocap (time, 19 parameters, errors, outcome)");
    command
        ->add_option("--rig", o->rig,
                     "Rig: a name stored in the corpus, a rig JSON file, or 'default'")
        ->default_val("default");
    command
        ->add_option("--method", o->fit.method,
                     "lm (projected Levenberg-Marquardt) or grid (the thesis's search)")
        ->default_val("lm")
        ->check(CLI::IsMember({"lm", "grid"}));
    command
        ->add_option("--smooth", o->fit.smooth,
                     "lm: temporal smoothness weight, mm² per parameter unit²")
        ->default_val(0.0)
        ->check(CLI::NonNegativeNumber);
    command
        ->add_option("--huber", o->fit.huberMm,
                     "lm: robust (Huber) loss threshold in mm; 0: least squares")
        ->default_val(0.0)
        ->check(CLI::NonNegativeNumber);
    command->add_flag(
        "!--fixed-head", o->fit.headPose,
        "lm: take the head alignment as exact (default: refit a rigid head pose per frame from the "
        "rig's head-rigid markers, jointly with the parameters)");
    command
        ->add_option("--calibrate", o->calibrate,
                     "START,END: calibrate the rig to the neutral frames [START, END) (0-based) "
                     "before fitting")
        ->delimiter(',');
    command->add_option(
        "--landmark", o->landmarks,
        "RIG=MARKER pairs registering the capture to the rig: a rig role (nose_tip, mouth_left, "
        "mouth_right, chin, ...) or rig marker, and a capture marker; default: shared names");
    command->add_flag("--scale", o->fit.scale, "Calibration also fits a uniform scale");
    command
        ->add_option(
            "--reference", o->reference,
            "With --mocap: head-reference markers to remove head motion first, comma-separated")
        ->delimiter(',');
    command
        ->add_option("--noise", o->noise,
                     "Per-axis marker noise in mm for the noise floor (default: from the take)")
        ->check(CLI::NonNegativeNumber);
    command->add_flag("--frames", o->frames, "Print the error of every frame after each stage");
    addFormatOption(*command, o->format);
    command->callback([o] {
        prepare(*o);
        if (!o->mocap.empty()) {
            if (!o->corpus.empty() || o->take != 0)
                throw CLI::ValidationError("--mocap",
                                           "give either CORPUS --take T or --mocap FILE, not both");
            if (o->output.empty()) throw CLI::ValidationError("--mocap", "needs -o PARAMS.csv");
            runFile(*o);
            return;
        }
        if (o->corpus.empty() || o->take == 0)
            throw CLI::ValidationError("fit", "needs CORPUS --take T, or --mocap FILE -o CSV");
        if (!o->reference.empty())
            throw CLI::ValidationError("--reference",
                                       "only with --mocap (use prosodb align for a stored take)");
        runCorpus(*o);
    });
}

const CommandRegistration kFit{"", 62, addFitCommand};

}  // namespace

}  // namespace prosodb::cli

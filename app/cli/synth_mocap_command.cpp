// app/cli/synth_mocap_command.cpp: `prosodb synth-mocap`, synthetic motion capture from phoneme
// timings.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "app/pipeline/phone_labels.h"
#include "app/pipeline/rig_lookup.h"
#include "app/pipeline/synth_mocap.h"
#include "db/corpus.h"
#include "importers/params_csv.h"
#include "schema/error.h"

namespace prosodb::cli {

namespace {

struct SynthOptions {
    std::string labels;
    std::string rig = "default";
    std::string output;
    std::string truth;
    std::string corpus;
    std::string bundle;
    std::string session;
    std::string targets = "default";
    pipeline::SynthMocapOptions synth;
    Format format = Format::kTable;
};

void runSynthMocap(const SynthOptions& o) {
    if (o.labels.empty() == o.bundle.empty())
        throw CLI::ValidationError("LABELS", "give either a label file or --corpus with --bundle");
    if (!o.bundle.empty() && o.corpus.empty())
        throw CLI::ValidationError("--bundle", "--bundle needs --corpus");
    const fitting::FaceRig rig(pipeline::loadRig(o.rig));
    const fitting::Coarticulation model(pipeline::loadVisemeTargets(o.targets));
    pipeline::PhoneLabels labels;
    if (o.labels.empty()) {
        db::Corpus corpus = db::Corpus::open(o.corpus, db::OpenMode::kReadOnly);
        labels = pipeline::readBundlePhones(corpus, o.session, o.bundle);
    } else {
        labels = pipeline::readPhoneLabels(o.labels);
    }
    pipeline::checkPhoneLabels(labels, model);
    const pipeline::SynthMocap synth =
        pipeline::synthesiseMocap(rig, model, labels.segments, o.synth);
    pipeline::writeSyntheticC3d(o.output, synth);
    if (!o.truth.empty()) importers::writeParamsCsv(o.truth, synth.truth);

    std::size_t missing = 0;
    for (std::uint8_t v : synth.take.valid) missing += v == 0;
    const nlohmann::json summary = {
        {"output", o.output},
        {"synthetic", true},
        {"description", synth.description},
        {"labels", labels.source},
        {"segments", labels.segments.size()},
        {"frames", synth.take.frames},
        {"rate", synth.take.frameRate},
        {"start", synth.take.audioOffset},
        {"markers", synth.take.markerCount()},
        {"object_markers", synth.objectMarkers},
        {"neutral_frames", synth.neutralFrames},
        {"condition", o.synth.condition},
        {"condition_scale", synth.conditionScale},
        {"noise_mm", o.synth.noiseMm},
        {"missing_samples", missing},
        {"truth", o.truth.empty() ? nlohmann::json() : nlohmann::json(o.truth)}};
    if (o.format == Format::kJson) {
        printJson(std::cout, summary);
    } else {
        Table table({"field", "value"});
        for (const char* key : {"output", "frames", "rate", "start", "markers", "neutral_frames",
                                "condition", "missing_samples"})
            table.add({key, summary[key].is_string() ? summary[key].get<std::string>()
                                                     : summary[key].dump()});
        table.print(std::cout);
    }
    std::cerr << fmt::format(
        "prosodb: the output is SYNTHETIC motion capture ({} frames at {} Hz from {}), marked so "
        "in its point "
        "descriptions; align it with --neutral-end {}{}\n",
        synth.take.frames, formatNumber(synth.take.frameRate), labels.source, synth.neutralFrames,
        synth.objectMarkers.empty() ? "" : " --noise-object obj:A,obj:B,obj:C,obj:D");
}

void addSynthMocapCommand(CLI::App& app) {
    auto o = std::make_shared<SynthOptions>();
    CLI::App* command =
        app.add_subcommand("synth-mocap",
                           "Synthesise a motion-capture take from phoneme timings: Cohen-Massaro "
                           "coarticulation over viseme targets, "
                           "the rig's forward model, head motion, a rigid reference object, marker "
                           "noise and dropouts (C3D, marked "
                           "synthetic)");
    command->add_option("LABELS", o->labels,
                        "Phoneme timings: a Praat TextGrid with a Phoneme or phones tier");
    command->add_option("--rig", o->rig, "Rig JSON file or 'default'")->default_val("default");
    command->add_option("-o,--output", o->output, "Output C3D file")->required();
    command->add_option("--truth", o->truth,
                        "Also write the parameters rendered, as a parameter CSV");
    command->add_option("--corpus", o->corpus, "Corpus to take the timings from (with --bundle)");
    command->add_option("--bundle", o->bundle, "Bundle whose Phoneme level gives the timings");
    command->add_option("--session", o->session,
                        "Session of the bundle (default: the only one that has it)");
    command->add_option("--targets", o->targets, "Viseme-target JSON file or 'default'")
        ->default_val("default");
    command
        ->add_option("--condition", o->synth.condition,
                     "Speaking condition: normal, loud, soft, fast, slow")
        ->default_val("normal");
    command
        ->add_option("--noise", o->synth.noiseMm, "Marker noise, mm (standard deviation per axis)")
        ->default_val(o->synth.noiseMm)
        ->check(CLI::Range(0.0, 100.0));
    command
        ->add_option("--dropout-rate", o->synth.dropoutRate,
                     "Dropout bursts per face marker per second")
        ->default_val(o->synth.dropoutRate)
        ->check(CLI::Range(0.0, 100.0));
    command->add_option("--dropout-frames", o->synth.dropoutFrames, "Mean dropout length, frames")
        ->default_val(o->synth.dropoutFrames)
        ->check(CLI::Range(1.0, 1e6));
    command
        ->add_option("--head-rotation", o->synth.headRotationDeg,
                     "Peak head rotation about each axis, degrees")
        ->default_val(o->synth.headRotationDeg)
        ->check(CLI::Range(0.0, 30.0));
    command
        ->add_option("--head-translation", o->synth.headTranslationMm,
                     "Peak head translation along each axis, mm")
        ->default_val(o->synth.headTranslationMm)
        ->check(CLI::Range(0.0, 100.0));
    command->add_flag("!--no-object", o->synth.referenceObject,
                      "Leave out the rigid reference object");
    command->add_option("--seed", o->synth.seed, "Random seed (noise, dropouts, head motion)")
        ->default_val(1u);
    command->add_option("--fps", o->synth.frameRate, "Frame rate, Hz")
        ->default_val(120.0)
        ->check(CLI::Range(1.0, 10000.0));
    addFormatOption(*command, o->format);
    command->callback([o] { runSynthMocap(*o); });
}

const CommandRegistration kSynthMocap{"", 64, addSynthMocapCommand};

}  // namespace

}  // namespace prosodb::cli

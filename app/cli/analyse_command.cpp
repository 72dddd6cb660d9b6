// app/cli/analyse_command.cpp: `prosodb analyse CORPUS`, F0, intensity and formant tracks for
// the corpus's bundles, stored in one transaction.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/dsp_options.h"
#include "app/cli/output.h"
#include "app/pipeline/analyse.h"
#include "db/corpus.h"

namespace prosodb::cli {

namespace {

void addAnalyseCommand(CLI::App& app) {
    struct Options {
        std::string corpus;
        bool f0 = false, intensity = false, formants = false, replaceFormants = false,
             force = false;
        PitchOptions pitch;
        IntensityOptions intensityOptions;
        FormantOptions formantOptions;
        std::string bundle;
        int jobs = 1;
        bool noSpeakerSettings = false;
    };
    auto o = std::make_shared<Options>();
    CLI::App* command =
        app.add_subcommand("analyse",
                           "Compute tracks f0 and intensity, or fm and bw (formants), by Praat's "
                           "algorithms for the corpus's bundles; re-running with the same "
                           "settings does nothing, with other settings replaces the tracks");
    command->add_option("CORPUS", o->corpus, "Corpus file")->required();
    command->add_flag("--f0", o->f0,
                      "Compute track f0 (f0 and intensity when none of --f0, --intensity and "
                      "--formants is given)");
    command->add_flag("--intensity", o->intensity, "Compute track intensity");
    command->add_flag("--formants", o->formants,
                      "Compute tracks fm and bw (Praat's To Formant (burg); one column per "
                      "formant, as emuR's forest)");
    addPitchOptions(*command, o->pitch, "--f0-method");
    command->add_flag("--replace-formants", o->replaceFormants,
                      "Let --formants replace fm and bw tracks made otherwise (an emuDB's "
                      "imported forest tracks)");
    addIntensityOptions(*command, o->intensityOptions, "intensity-");
    addFormantOptions(*command, o->formantOptions, "formant-");
    command->add_flag("--force", o->force,
                      "Let tracks with hand corrections (prosodb edit CORPUS track) be replaced, "
                      "the corrections with them, when the settings differ");
    command->add_option("--bundle", o->bundle,
                        "Only bundles whose session/name matches this regular expression");
    command->add_option("--jobs", o->jobs, "Bundles analysed at once")
        ->default_str("1")
        ->check(CLI::PositiveNumber);
    command->add_flag("--no-speaker-settings", o->noSpeakerSettings,
                      "Do not take the formant ceiling (5000 Hz m, 5500 Hz f) and the pitch "
                      "range (75-300 Hz m, 100-500 Hz f) from each speaker's sex (prosodb "
                      "speakers); they are taken only where the options do not set them");
    command->callback([o, command] {
        pipeline::AnalyseOptions options;
        const bool chosen = o->f0 || o->intensity || o->formants;
        options.f0 = o->f0 || !chosen;
        options.intensity = o->intensity || !chosen;
        options.formants = o->formants;
        options.replaceOtherFormants = o->replaceFormants;
        options.replaceCorrected = o->force;
        options.formantSettings = o->formantOptions.settings();
        options.pitch = o->pitch.settings();
        options.intensitySettings = o->intensityOptions.settings();
        options.bundlePattern = o->bundle;
        options.jobs = o->jobs;
        options.speakerSettings = !o->noSpeakerSettings;
        options.formantCeilingGiven = command->get_option("--formant-ceiling")->count() > 0;
        options.pitchRangeGiven = command->get_option("--pitch-floor")->count() > 0 ||
                                  command->get_option("--pitch-ceiling")->count() > 0;
        db::Corpus corpus = db::Corpus::open(o->corpus);
        const bool progress = showProgress();
        const auto report = pipeline::analyseCorpus(
            corpus, options,
            [progress](std::size_t done, std::size_t all, const std::string& bundle) {
                if (progress)
                    std::cerr << "\ranalysing " << done << "/" << all << " " << bundle << "\x1b[K";
            });
        if (progress) std::cerr << '\n';
        std::cerr << "analysed " << report.bundles << (report.bundles == 1 ? " bundle" : " bundles")
                  << ": " << report.written << " tracks written, " << report.unchanged
                  << " already up to date\n";
        for (const pipeline::SpeakerAnalysis& s : report.speakers) {
            std::string what;
            if (options.f0)
                what += fmt::format(", pitch {:g}-{:g} Hz", s.pitchFloor, s.pitchCeiling);
            if (options.formants)
                what += fmt::format(", formant ceiling {:g} Hz", s.formantCeiling);
            std::cerr << fmt::format("speaker {} ({} {}){} ({})\n", s.speaker, s.bundles,
                                     s.bundles == 1 ? "bundle" : "bundles", what, s.from);
        }
    });
}

const CommandRegistration kAnalyse{"", 55, addAnalyseCommand};

}  // namespace

}  // namespace prosodb::cli

// app/cli/analyse_command.cpp: `prosodb analyse CORPUS`, F0, intensity and formant tracks for
// the corpus's bundles, stored in one transaction.
#include <iostream>
#include <memory>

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
        bool f0 = false, intensity = false, formants = false, replaceFormants = false;
        PitchOptions pitch;
        IntensityOptions intensityOptions;
        FormantOptions formantOptions;
        std::string bundle;
        int jobs = 1;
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
    command->add_option("--bundle", o->bundle,
                        "Only bundles whose session/name matches this regular expression");
    command->add_option("--jobs", o->jobs, "Bundles analysed at once")
        ->default_str("1")
        ->check(CLI::PositiveNumber);
    command->callback([o] {
        pipeline::AnalyseOptions options;
        const bool chosen = o->f0 || o->intensity || o->formants;
        options.f0 = o->f0 || !chosen;
        options.intensity = o->intensity || !chosen;
        options.formants = o->formants;
        options.replaceOtherFormants = o->replaceFormants;
        options.formantSettings = o->formantOptions.settings();
        options.pitch = o->pitch.settings();
        options.intensitySettings = o->intensityOptions.settings();
        options.bundlePattern = o->bundle;
        options.jobs = o->jobs;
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
    });
}

const CommandRegistration kAnalyse{"", 55, addAnalyseCommand};

}  // namespace

}  // namespace prosodb::cli

// app/cli/import_festival_command.cpp: `prosodb import festival CORPUS TEXTFILE...`.
#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "app/pipeline/import_festival.h"
#include "db/corpus.h"

namespace prosodb::cli {

namespace {

void addImportFestival(CLI::App& import) {
    struct Options {
        std::string corpus;
        std::vector<std::string> files;
        std::string mediaDir;
        double f0Mean = 0;
        double f0Range = 0;
        pipeline::FestivalImportOptions import;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command =
        import.add_subcommand("festival",
                              "Synthesise each line of the text files with Festival and import it "
                              "as a bundle (<file stem>_<line>) "
                              "with Festival's Phrase, Word (part of speech), Syllable (stress, "
                              "accent), Phoneme (ARPAbet with "
                              "stress) and timed Phonetic segments; blank lines and lines starting "
                              "with # are skipped; all in one "
                              "transaction");
    command
        ->add_option("CORPUS", options->corpus,
                     "Corpus file (with the thesis hierarchy, the default of prosodb init)")
        ->required();
    command->add_option("TEXTFILE", options->files, "Text files, one utterance per line")
        ->required();
    command
        ->add_option("--session", options->import.session,
                     "Session of the bundles (created when new)")
        ->default_str("0000");
    command->add_option("--speaker", options->import.speaker, "Speaker of a new session");
    command->add_option("--condition", options->import.condition,
                        "Speaking condition of a new session: normal, loud, soft, fast, slow, ...");
    command
        ->add_option(
            "--duration-stretch", options->import.controls.durationStretch,
            "Festival's Duration_Stretch: every duration times X (2 = half as fast), in (0.1, 10]")
        ->default_str("1");
    command->add_option(
        "--f0-mean", options->f0Mean,
        "Target F0 mean of Festival's LR intonation model, Hz [20, 1000] (default: the voice's)");
    command->add_option("--f0-range", options->f0Range,
                        "Target F0 spread (standard deviation) of Festival's LR intonation model, "
                        "Hz [0, 500] (default: the voice's)");
    command
        ->add_option("--gain", options->import.controls.gain,
                     "Linear gain on the wave (2 = +6 dB; Festival clips), in (0, 100]")
        ->default_str("1");
    command->add_option("--voice", options->import.controls.voice,
                        "Festival voice, e.g. kal_diphone (default: Festival's)");
    command->add_option(
        "--media-dir", options->mediaDir,
        "Folder for the waves (default: <corpus stem>_festival/<session> beside the corpus)");
    command->add_flag("--embed", options->import.embed,
                      "Store the waves inside the corpus instead of as files");
    command->callback([options, command] {
        pipeline::FestivalImportOptions settings = options->import;
        if (command->count("--f0-mean")) settings.controls.f0Mean = options->f0Mean;
        if (command->count("--f0-range")) settings.controls.f0Range = options->f0Range;
        settings.mediaDir = options->mediaDir;
        db::Corpus corpus = db::Corpus::open(options->corpus);
        std::vector<std::filesystem::path> files(options->files.begin(), options->files.end());
        if (showProgress()) std::cerr << "synthesising with Festival...\x1b[K" << std::flush;
        const auto summary = pipeline::importFestival(corpus, files, settings);
        if (showProgress()) std::cerr << "\r\x1b[K";
        if (summary.clippedSamples > 0) {
            warn(std::to_string(summary.clippedSamples) +
                 " samples clipped at full scale: --gain " + formatNumber(settings.controls.gain) +
                 " is too high for these lines");
        }
        std::cerr << "imported " << summary.bundles.size()
                  << (summary.bundles.size() == 1 ? " bundle" : " bundles") << " into session "
                  << settings.session << ": " << summary.items << " items, " << summary.links
                  << " links";
        if (!summary.mediaDir.empty()) std::cerr << "; waves in " << summary.mediaDir.string();
        std::cerr << '\n';
    });
}

const CommandRegistration kImportFestival{"import", 60, addImportFestival};

}  // namespace

}  // namespace prosodb::cli

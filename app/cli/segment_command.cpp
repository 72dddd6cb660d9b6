// app/cli/segment_command.cpp: `prosodb segment CORPUS --prompts FILE|DIR`, the corpus's
// recordings aligned to their prompts and written as the thesis hierarchy.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "app/pipeline/segment.h"
#include "db/corpus.h"
#include "importers/prompt_list.h"
#include "schema/error.h"

namespace prosodb::cli {

namespace {

void printSegmentSummary(const pipeline::SegmentSummary& summary,
                         Format format,
                         pipeline::AlignerKind aligner) {
    if (format == Format::kJson) {
        nlohmann::json out{{"aligner", pipeline::alignerName(aligner)},
                           {"segmented", nlohmann::json::array()},
                           {"failed", nlohmann::json::array()},
                           {"letters_to_sound", summary.lettersToSound}};
        for (const auto& b : summary.segmented) {
            out["segmented"].push_back({{"bundle", b.bundle},
                                        {"words", b.words},
                                        {"phones", b.phones},
                                        {"pauses", b.pauses},
                                        {"mean_confidence", b.meanConfidence},
                                        {"low_confidence_boundaries", b.lowConfidence}});
        }
        for (const auto& f : summary.failed)
            out["failed"].push_back({{"bundle", f.bundle}, {"reason", f.reason}});
        printJson(std::cout, out);
        return;
    }
    Table table({"bundle", "words", "phones", "pauses", "mean confidence", "under 0.5"},
                {false, true, true, true, true, true});
    for (const auto& b : summary.segmented) {
        table.add({b.bundle, std::to_string(b.words), std::to_string(b.phones),
                   std::to_string(b.pauses), fmt::format("{:.2f}", b.meanConfidence),
                   std::to_string(b.lowConfidence)});
    }
    if (!table.empty()) table.print(std::cout);
}

void addSegmentCommand(CLI::App& app) {
    struct Options {
        std::string corpus, prompts, bundle, aligner = "hmm", lexicon, dictionary, model;
        int jobs = 1;
        double pauseRefinement = pipeline::kPauseRefinementDb;
        bool replace = false, force = false;
        Format format = Format::kTable;
    };
    auto o = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "segment",
        "Align each bundle's recording to its prompt and write the thesis hierarchy (Utterance > "
        "Phrase > Word > Syllable > Phoneme > Phonetic, pauses as pau), each boundary with the "
        "aligner's confidence; one transaction per bundle, failures reported and left as they "
        "were (exit code 1)");
    command->add_option("CORPUS", o->corpus, "Corpus file")->required();
    command
        ->add_option("--prompts", o->prompts,
                     "Prompt list (lines of bundle<TAB>text; bundle may be session/bundle) or a "
                     "folder of BUNDLE.txt / BUNDLE.lab texts")
        ->required();
    command->add_option("--bundle", o->bundle,
                        "Only bundles whose session/name matches this regular expression");
    command
        ->add_option("--aligner", o->aligner,
                     "hmm: Viterbi over CMU Sphinx's US English triphone HMMs "
                     "(pocketsphinx-en-us); dtw: warp against Festival's rendering of the prompt "
                     "(Festvox's way, the thesis's)")
        ->default_str("hmm")
        ->check(CLI::IsMember({"hmm", "dtw"}));
    command->add_option("--lexicon", o->lexicon,
                        "CMU-format dictionary whose pronunciations take precedence over "
                        "Festival's CMU lexicon");
    command->add_option("--dictionary", o->dictionary,
                        "The CMU dictionary words are looked up in to report those Festival "
                        "pronounced by letter-to-sound rules (default: Festival's "
                        "cmudict-0.4.out)");
    command->add_option("--model", o->model,
                        "Sphinx acoustic model folder for --aligner hmm (default: "
                        "$PROSODB_SPHINX_MODEL, else Debian's pocketsphinx-en-us)");
    command->add_option("--jobs", o->jobs, "Bundles aligned at once")
        ->default_str("1")
        ->check(CLI::PositiveNumber);
    command
        ->add_option("--pause-refinement", o->pauseRefinement,
                     "Move each pause's edges into the speech, to where the intensity comes "
                     "within this many dB of the recording's loudest (at most 80 ms); 0 = off")
        ->default_str("40");
    command->add_flag("--replace", o->replace, "Segment bundles that have items again");
    command->add_flag("--force", o->force,
                      "With --replace: also bundles with hand edits in the edit log");
    addFormatOption(*command, o->format);
    command->callback([o] {
        if (o->force && !o->replace)
            throw CLI::ValidationError("--force", "is given only together with --replace");
        pipeline::SegmentOptions options;
        options.prompts = importers::readPrompts(o->prompts);
        options.bundlePattern = o->bundle;
        options.aligner = *pipeline::alignerFromName(o->aligner);
        options.lexicon = o->lexicon;
        options.dictionary = o->dictionary;
        options.model = o->model;
        options.jobs = o->jobs;
        options.pauseRefinementDb = o->pauseRefinement;
        options.replace = o->replace;
        options.force = o->force;
        db::Corpus corpus = db::Corpus::open(o->corpus);
        const bool progress = showProgress();
        const pipeline::SegmentSummary summary = pipeline::segmentBundles(
            corpus, options,
            [progress](std::size_t done, std::size_t all, const std::string& bundle) {
                if (progress)
                    std::cerr << "\rsegmenting " << done << "/" << all << " " << bundle << "\x1b[K";
            });
        if (progress) std::cerr << '\n';
        printSegmentSummary(summary, o->format, options.aligner);
        if (!summary.lettersToSound.empty()) {
            std::string words;
            for (const std::string& w : summary.lettersToSound)
                words += (words.empty() ? "" : ", ") + w;
            warn(
                fmt::format("{} word{} in neither the lexicon nor the CMU dictionary, pronounced "
                            "by Festival's letter-to-sound rules (check them, or add them with "
                            "--lexicon): {}",
                            summary.lettersToSound.size(),
                            summary.lettersToSound.size() == 1 ? "" : "s", words));
        }
        for (const auto& f : summary.failed) warn(fmt::format("{}: {}", f.bundle, f.reason));
        std::cerr << fmt::format("segmented {} bundle{} with the {} aligner",
                                 summary.segmented.size(), summary.segmented.size() == 1 ? "" : "s",
                                 pipeline::alignerName(options.aligner));
        if (!summary.failed.empty()) std::cerr << fmt::format("; {} failed", summary.failed.size());
        std::cerr << '\n';
        if (!summary.failed.empty()) {
            throw schema::Error(schema::ErrorKind::kInvalidArgument, "segment",
                                fmt::format("{} of {} bundles were not segmented (listed above)",
                                            summary.failed.size(),
                                            summary.failed.size() + summary.segmented.size()));
        }
    });
}

const CommandRegistration kSegment{"", 52, addSegmentCommand};

}  // namespace

}  // namespace prosodb::cli

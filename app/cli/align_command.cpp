// app/cli/align_command.cpp: `prosodb align CORPUS --take T`, head-motion removal, noise, gaps and
// filtering.
#include <cmath>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "app/pipeline/align_take.h"
#include "db/corpus.h"

namespace prosodb::cli {

namespace {

using nlohmann::json;

void addAlignCommand(CLI::App& app) {
    struct Options {
        std::string corpus;
        schema::RowId take = 0;
        pipeline::AlignOptions align;
        bool residuals = false;
        Format format = Format::kTable;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "align",
        "Remove rigid head motion from a take (per-frame Umeyama fit of the head-reference markers "
        "to "
        "their neutral pose), estimate the marker noise, fill short gaps and low-pass; store the "
        "result as a derived take");
    command->add_option("CORPUS", options->corpus, "Corpus file")->required();
    command->add_option("--take", options->take, "Id of the take to align (see prosodb info)")
        ->required();
    command
        ->add_option(
            "--reference", options->align.reference,
            "Head-reference markers, comma-separated (default: jig1:LOH,jig1:LIH,jig1:RMH,jig1:ROH,"
            "jig1:UPV,jig1:MIDV,jig1:LOWV)")
        ->delimiter(',');
    command
        ->add_option(
            "--noise-object", options->align.noiseObject,
            "Markers of a rigid object beside the speaker, comma-separated, for the noise estimate "
            "(default: the head-reference residual)")
        ->delimiter(',');
    command
        ->add_option("--neutral-start", options->align.neutralStart,
                     "First frame (0-based) of the neutral stretch")
        ->default_val(0);
    command->add_option("--neutral-end", options->align.neutralEnd,
                        "Frame after the neutral stretch (default: the end of the take)");
    command
        ->add_option("--outlier-factor", options->align.outlierFactor,
                     "Reject a reference marker beyond this many times the take's median residual")
        ->default_val(4.0)
        ->check(CLI::PositiveNumber);
    command
        ->add_option("--fill-gaps", options->align.fillGaps,
                     "Fill gaps of up to N frames by cubic spline")
        ->default_val(0)
        ->check(CLI::NonNegativeNumber);
    command
        ->add_option("--lowpass", options->align.lowpassHz,
                     "Zero-phase Butterworth low-pass cut-off, Hz (0: none)")
        ->default_val(0.0)
        ->check(CLI::NonNegativeNumber);
    command
        ->add_option("--lowpass-order", options->align.lowpassOrder,
                     "Butterworth order (even, 2-8)")
        ->default_val(4);
    command->add_option("--name", options->align.name,
                        "Name of the derived take (default: <take>-aligned)");
    command->add_flag("--residuals", options->residuals,
                      "Print the reference residual of every frame");
    addFormatOption(*command, options->format);
    command->callback([options] {
        db::Corpus corpus = db::Corpus::open(options->corpus);
        const pipeline::AlignResult r = pipeline::alignTake(corpus, options->take, options->align);
        const schema::MocapTake& t = r.take;
        std::cerr << fmt::format(
            "stored take {} (id {}): {} of {} frames aligned, noise {:.3f} mm ({})\n", t.name, t.id,
            r.solvedFrames, t.frames, r.noise.rms, r.noiseSource);
        json summary = {{"take", t.id},
                        {"name", t.name},
                        {"derivation", t.derivation},
                        {"frames", t.frames},
                        {"solved_frames", r.solvedFrames},
                        {"rejected_samples", r.rejected},
                        {"gaps_filled", r.gapsFilled},
                        {"residual_median_mm", r.medianResidualMm},
                        {"residual_max_mm", r.maxResidualMm},
                        {"noise_x_mm", r.noise.x},
                        {"noise_y_mm", r.noise.y},
                        {"noise_z_mm", r.noise.z},
                        {"noise_mm", r.noise.rms},
                        {"noise_source", r.noiseSource}};
        if (options->residuals) {
            if (options->format == Format::kJson) {
                json frames = json::array();
                for (std::size_t f = 0; f < t.residuals.size(); ++f) {
                    const float v = t.residuals[f];
                    frames.push_back(
                        {{"frame", f},
                         {"time", t.audioOffset + static_cast<double>(f) / t.frameRate},
                         {"residual_mm", std::isfinite(v) ? json(v) : json(nullptr)}});
                }
                summary["residuals"] = frames;
            } else {
                Table table({"frame", "time", "residual_mm"}, {true, true, true});
                for (std::size_t f = 0; f < t.residuals.size(); ++f) {
                    const float v = t.residuals[f];
                    table.add({std::to_string(f),
                               formatNumber(t.audioOffset + static_cast<double>(f) / t.frameRate),
                               std::isfinite(v) ? formatNumber(v, 4) : "-"});
                }
                table.print(std::cout);
                return;
            }
        }
        if (options->format == Format::kJson) {
            printJson(std::cout, summary);
            return;
        }
        Table table({"field", "value"});
        for (const auto& [key, value] : summary.items()) {
            table.add({key, value.is_string()           ? value.get<std::string>()
                            : value.is_number_integer() ? std::to_string(value.get<std::int64_t>())
                                                        : formatNumber(value.get<double>())});
        }
        table.print(std::cout);
    });
}

const CommandRegistration kAlign{"", 60, addAlignCommand};

}  // namespace

}  // namespace prosodb::cli

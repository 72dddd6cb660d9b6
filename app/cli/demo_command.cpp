// app/cli/demo_command.cpp: `prosodb demo [DIR]`, the thesis's prosody study end to end, with its
// report.
#include <cstdlib>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/demo_report.h"
#include "app/cli/output.h"
#include "app/pipeline/demo.h"
#include "app/platform/data_dir.h"
#include "app/platform/subprocess.h"
#include "schema/error.h"

namespace prosodb::cli {

namespace {

struct DemoCommandOptions {
    pipeline::DemoOptions demo;
    std::string dir = "demo";
    bool noStudio = false;
};

// The studio program installed beside this one, when there is one.
std::filesystem::path studioProgram() {
    const std::filesystem::path dir = platform::executableDir();
    if (dir.empty()) return {};
    std::error_code ec;
    const auto studio = dir / "prosodb-studio";
    return std::filesystem::exists(studio, ec) ? studio : std::filesystem::path();
}

void openStudio(const std::filesystem::path& corpus) {
    const auto studio = studioProgram();
    if (studio.empty()) {
        std::cerr << "demo: prosodb-studio is not built beside prosodb; open the corpus with it "
                     "yourself\n";
        return;
    }
    std::cerr << "demo: opening the studio on " << corpus.string() << "\n";
    try {
        platform::startDetached(studio, {corpus.string()});
    } catch (const schema::Error& e) {
        std::cerr << "demo: " << e.where() << ": " << e.message()
                  << "; open the corpus with the studio yourself\n";
    }
}

void runDemo(DemoCommandOptions& o) {
    o.demo.dir = o.dir;
    std::cerr << "demo: building the thesis's prosody corpus in " << o.dir
              << "; its motion capture is SYNTHETIC (made by prosodb's synthesiser from Festival's "
                 "timings), "
                 "not recorded\n";
    const bool progress = showProgress();
    std::string lastStage;
    const pipeline::DemoResult result = pipeline::buildDemo(
        o.demo, [&](const std::string& stage, std::size_t done, std::size_t total) {
            if (stage != lastStage) {
                if (progress && !lastStage.empty()) std::cerr << "\n";
                if (!progress) std::cerr << "demo: " << stage << "\n";
                lastStage = stage;
            }
            if (progress)
                std::cerr << fmt::format("\rdemo: {} {}/{}", stage, done + 1, total) << std::flush;
        });
    if (progress) std::cerr << "\n";
    for (const auto& stage : result.stages) {
        std::cerr << fmt::format("demo: {:<70} {:7.1f} s  {}\n", stage.name, stage.seconds,
                                 stage.summary);
    }
    const std::filesystem::path index = writeDemoReport(result);
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if (!o.noStudio && ((display && *display) || (wayland && *wayland))) {
        openStudio(result.corpus);
    }
    // The closing lines are what a newcomer reads last: what was made, where, and what to try.
    const std::string corpus = result.corpus.string();
    std::cerr
        << fmt::format(
               "demo: made {}: {} bundles of Festival speech, {} takes of SYNTHETIC motion capture "
               "and {} fits\n",
               corpus, result.bundles, result.takes, result.fits)
        << "demo: the report is " << index.string() << "\n"
        << "demo: try next:\n"
        << "  prosodb info " << corpus << "\n"
        << "  prosodb query " << corpus << " \"[Word =~ .* ^ Phoneme == AH1]\"\n"
        << "  prosodb compare " << corpus << " \"Phoneme == AH0\" \"Phoneme == AH1\"\n"
        << "  prosodb-studio " << corpus << "\n";
}

void addDemoCommand(CLI::App& app) {
    auto o = std::make_shared<DemoCommandOptions>();
    CLI::App* command = app.add_subcommand("demo",
                                           "Build the demo corpus (the thesis's prosody corpus: "
                                           "Festival speech in six sessions, normal x2, loud, "
                                           "soft, fast, slow; SYNTHETIC motion capture), analyse "
                                           "and fit it, compare AH0 with AH1, and write a "
                                           "report");
    command->add_option("DIR", o->dir, "Folder for demo.prosodb, audio/, mocap/ and report/")
        ->capture_default_str();
    command
        ->add_option("--items", o->demo.items, "Only the first N prompts of the corpus (0: all 71)")
        ->capture_default_str();
    command
        ->add_option("--sessions", o->demo.sessions,
                     "Only these sessions (normal_1 normal_2 loud soft fast slow)")
        ->delimiter(',');
    command->add_option(
        "--bundles", o->demo.bundles,
        "A large corpus of the same shape instead: N bundles, the prompts repeated over as many "
        "sessions as it takes (for benchmarks and the studio's stress tests)");
    command->add_option("--seed", o->demo.seed, "Seed of the synthetic motion capture")
        ->capture_default_str();
    command->add_option("--noise", o->demo.noiseMm, "Synthetic marker noise, mm per axis")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 5.0));
    command->add_option("--jobs", o->demo.jobs, "Bundles analysed at once")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    command->add_flag("--no-studio", o->noStudio,
                      "Do not open the studio at the end, even with a display");
    command->callback([o] { runDemo(*o); });
}

const CommandRegistration kDemo{"", 5, addDemoCommand};

}  // namespace

}  // namespace prosodb::cli

// app/cli/run.cpp: the program's parser, and the one place errors become messages and exit codes.
#include <algorithm>
#include <exception>
#include <iostream>
#include <vector>

#include "app/cli/commands.h"
#include "schema/error.h"
#include "schema/version.h"

namespace prosodb::cli {

namespace {

struct Entry {
    std::string parent;
    int order;
    AddCommand add;
};

std::vector<Entry>& registry() {
    static std::vector<Entry> entries;
    return entries;
}

}  // namespace

CommandRegistration::CommandRegistration(std::string parent, int order, AddCommand add) {
    registry().push_back({std::move(parent), order, std::move(add)});
}

int run(int argc, char** argv) {
    CLI::App app{
        "prosodb: an audio-visual speech prosody corpus database.\n"
        "Audio, EMU-style annotation hierarchies, F0 and intensity, facial motion capture and\n"
        "fitted lip-model parameters in one corpus file, with a query language over them.",
        "prosodb"};
    app.set_version_flag("--version", schema::projectVersion());
    app.require_subcommand(1);
    std::vector<Entry> entries = registry();
    std::stable_sort(entries.begin(), entries.end(),
                     [](const Entry& a, const Entry& b) { return a.order < b.order; });
    for (const Entry& e : entries) {
        if (e.parent.empty()) e.add(app);
    }
    for (const Entry& e : entries) {
        if (e.parent.empty()) continue;
        CLI::App* parent = nullptr;
        for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
            if (sub->get_name() == e.parent) parent = sub;
        }
        if (!parent) {
            std::cerr << "prosodb: internal error: no command '" << e.parent << "' to extend\n";
            return 1;
        }
        e.add(*parent);
    }
    try {
        app.parse(argc, argv);
        return 0;
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "prosodb: usage error: " << e.what() << "\n"
                  << "Run with --help for more information.\n";
        return 2;
    } catch (const schema::Error& e) {
        std::cerr << "prosodb: error: " << e.what() << '\n';
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "prosodb: error: " << e.what() << '\n';
        return 1;
    }
}

}  // namespace prosodb::cli

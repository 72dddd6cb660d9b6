// app/cli/run.cpp: the program's parser, and the one place errors become messages and exit codes.
#include <exception>
#include <iostream>

#include "app/cli/commands.h"
#include "schema/error.h"

#ifndef PROSODB_VERSION
#define PROSODB_VERSION "0.0.0"
#endif

namespace prosodb::cli {

int run(int argc, char** argv) {
    CLI::App app{"prosodb: an audio-visual speech prosody corpus database.\n"
                 "Audio, EMU-style annotation hierarchies, F0 and intensity, facial motion capture and\n"
                 "fitted lip-model parameters in one corpus file, with a query language over them.",
                 "prosodb"};
    app.set_version_flag("--version", PROSODB_VERSION);
    app.require_subcommand(1);
    app.fallthrough(false);
    addInitCommand(app);
    addImportCommand(app);
    addInfoCommand(app);
    addInspectCommand(app);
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

// app/cli/main.cpp: the prosodb command-line program.
#include "app/cli/commands.h"

int main(int argc, char** argv) {
    return prosodb::cli::run(argc, argv);
}

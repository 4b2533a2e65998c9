// The one Seedwood executable: no argument opens the editor, subcommands do headless work.
#include "cli/command_line.h"

int main(int argc, char** argv) { return seedwood::editor::runCommandLine(argc, argv); }

// platoonsim: the command-line program (apps/platoonsim/cli.cpp).
#include "command.hpp"

int main(int argc, char** argv) { return psim::app::run_cli(argc, argv).status; }

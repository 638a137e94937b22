#include "cli/cli.hpp"

int main(int argc, char** argv) { return cgstep::runMain(argc, argv); }

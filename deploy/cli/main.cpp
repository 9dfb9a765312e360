// covernet: the front door. Each subcommand lives in its own file.
#include <CLI/CLI.hpp>

#include <cstdio>

int main(int argc, char** argv) {
  CLI::App app{"covernet: distributed mobile-sensing coverage missions"};
  app.require_subcommand(1);
  CLI11_PARSE(app, argc, argv);
  return 0;
}

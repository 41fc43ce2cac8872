// aerocouple: command-line front end of AeroCouple. Parses arguments, hands the work to libcouple
// and maps failures onto exit codes (0 ok, 3 some points without numbers, 2 bad input, 1 other
// failure or nothing computed).
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "aero/error.hpp"
#include "bl/error.hpp"
#include "commands.hpp"
#include "couple/error.hpp"
#include "terminal.hpp"

int main(int argc, char** argv) {
  using namespace aerocouple_cli;
  CLI::App app{
      "AeroCouple: aerodynamic coefficients of missiles and rockets by coupling a linearized-\n"
      "potential panel method with a compressible boundary-layer solver.\n"
      "Units: SI (metres, pascals, kelvin) in files unless a case says otherwise; angles in "
      "degrees.",
      "aerocouple"};
  app.set_version_flag("--version", std::string("aerocouple ") + AEROCOUPLE_VERSION);
  app.require_subcommand(1, 1);
  app.footer(
      "Exit codes: 0 done (every requested point has numbers); 3 some points failed or were\n"
      "refused, the rest are written; 1 no point computed, or an internal error; 2 bad input\n"
      "(arguments, case file, geometry, an output folder that cannot be written); 130 / 143\n"
      "run stopped by SIGINT / SIGTERM (the finished Mach numbers are written).\n"
      "Run 'aerocouple SUBCOMMAND --help' for the options of one subcommand.");

  Action action;
  AddGeometryCommand(app, action);
  AddFitCommand(app, action);
  AddBlCommand(app, action);
  AddInviscidCommand(app, action);
  AddRunCommand(app, action);
  AddValidateCommand(app, action);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  try {
    return action ? action() : kExitFailure;
  } catch (const couple::CaseError& e) {
    std::cerr << "error: " << TerminalSafe(e.what()) << "\n";
    return kExitBadInput;
  } catch (const aero::InvalidArgument& e) {
    std::cerr << "error: " << TerminalSafe(e.what()) << "\n";
    return kExitBadInput;
  } catch (const couple::InvalidArgument& e) {
    std::cerr << "error: " << TerminalSafe(e.what()) << "\n";
    return kExitBadInput;
  } catch (const bl::InvalidArgument& e) {
    std::cerr << "error: " << TerminalSafe(e.what()) << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << TerminalSafe(e.what()) << "\n";
    return kExitFailure;
  }
}

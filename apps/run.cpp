#include "apps/run.hpp"

#include "options/parse.hpp"

#include <boost/program_options/errors.hpp>
#include <exception>
#include <iostream>
#include <new>

#include "core/common/errors.hpp"
#include "core/chute/chute_output.hpp"

namespace dem::apps {

namespace {

template <int Dim>
void usage(std::ostream& out, const std::string& program) {
  out << "usage: " << program << " <command> [options]\n\n"
      << "Base roughness of granular chute flows (Jing, Kwok, Leung & Sobral), "
      << (Dim == 2 ? "2D: bases of discs" : "3D: bases of spheres") << ".\n\n"
      << "commands:\n"
      << "  roughness   R_a, R_p and the slip class of a base (file, or the built-in example)\n"
      << "  bounds      the bounds of R_a against Phi (Fig. 9), optimal packings\n"
      << "  base        generate a base of Table I (or for a target R_a), write it as CSV and VTK\n"
      << "  chute       a chute flow over a base to a steady state: v_xb/v_xs, profiles, VTK\n"
      << "  sweep       a Table I set's parameter list as chute runs: results.csv and figures\n"
      << "  analyze     the chute measurements of a run made elsewhere (LAMMPS dumps, VTK series)\n\n"
      << "'" << program << " <command> --help' lists the options of a command.\n";
}

}  // namespace

template <int Dim>
int run(int argc, char** argv) {
  const std::string program = Dim == 2 ? "dem2d" : "dem3d";
  if (argc < 2) {
    usage<Dim>(std::cerr, program);
    return 2;
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  const std::string where = program + " " + command;
  // A report that could not be written is a failure (a full disk, a closed
  // pipe): standard output is checked once the command is done.
  auto checked = [&](int rc) {
    std::cout.flush();
    if (!std::cout) {
      std::cerr << where << ": error: writing the standard output failed (disk full or pipe closed?)\n";
      return 1;
    }
    return rc;
  };
  try {
    using Command = int (*)(const std::string&, const std::vector<std::string>&);
    for (const auto& [name, f] : {std::pair<const char*, Command>{"roughness", roughness_command<Dim>},
                                  {"bounds", bounds_command<Dim>}, {"base", base_command<Dim>},
                                  {"chute", chute_command<Dim>}, {"sweep", sweep_command<Dim>},
                                  {"analyze", analyze_command<Dim>}})
      if (command == name) return checked(f(program, args));
    if (command == "--help" || command == "-h" || command == "help") {
      usage<Dim>(std::cout, program);
      return checked(0);
    }
    std::cerr << program << ": unknown command '" << command << "'\n";
    usage<Dim>(std::cerr, program);
    return 2;
  } catch (const RunInterrupted& e) {
    std::cerr << "\n" << where << ": " << e.what() << "\n";
    return 128 + e.signal();
  } catch (const InputError& e) {
    std::cerr << where << ": error: " << e.what() << "\n";
    return 2;
  } catch (const boost::program_options::error& e) {
    bool risky = false;
    for (const auto& a : args) risky = risky || a.find('%') != std::string::npos;
    std::cerr << where << ": error: " << option_error_text(e, risky) << " (see '" << where << " --help')\n";
    return 2;
  } catch (const std::runtime_error& e) {  // SimulationError, IoError, OutOfMemoryError: said as errors
    const bool ours = dynamic_cast<const SimulationError*>(&e) || dynamic_cast<const IoError*>(&e) ||
                      dynamic_cast<const OutOfMemoryError*>(&e);
    std::cerr << where << (ours ? ": error: " : ": internal error: ") << e.what() << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << where << ": error: out of memory: the run asked for more than this machine has (check the sizes: "
              << "the box, --height, --phi, a file's declared counts)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << where << ": internal error: " << e.what() << "\n";
    return 1;
  }
}

template int run<2>(int, char**);
template int run<3>(int, char**);

}  // namespace dem::apps

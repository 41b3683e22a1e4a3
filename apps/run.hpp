#pragma once
/** @file
 * @brief Entry point of dem2d / dem3d: one program, instantiated per dimension.
 */
#include <string>
#include <vector>

namespace dem::apps {

/** @brief Parses the subcommand and runs it; catches and reports every
 *  error. @return 0 on success, 1 on a runtime failure, 2 on bad input. */
template <int Dim>
int run(int argc, char** argv);

/** Subcommands; each takes the arguments after its name. */
template <int Dim>
int roughness_command(const std::string& program, const std::vector<std::string>& args);
template <int Dim>
int bounds_command(const std::string& program, const std::vector<std::string>& args);
template <int Dim>
int base_command(const std::string& program, const std::vector<std::string>& args);

template <int Dim>
int sweep_command(const std::string& program, const std::vector<std::string>& args);
template <int Dim>
int chute_command(const std::string& program, const std::vector<std::string>& args);
template <int Dim>
int analyze_command(const std::string& program, const std::vector<std::string>& args);

extern template int run<2>(int, char**);
extern template int run<3>(int, char**);
extern template int roughness_command<2>(const std::string&, const std::vector<std::string>&);
extern template int roughness_command<3>(const std::string&, const std::vector<std::string>&);
extern template int bounds_command<2>(const std::string&, const std::vector<std::string>&);
extern template int bounds_command<3>(const std::string&, const std::vector<std::string>&);
extern template int base_command<2>(const std::string&, const std::vector<std::string>&);
extern template int base_command<3>(const std::string&, const std::vector<std::string>&);
extern template int sweep_command<2>(const std::string&, const std::vector<std::string>&);
extern template int sweep_command<3>(const std::string&, const std::vector<std::string>&);
/** @brief Parses `args` as `chute` would (options and their values only,
 *  nothing read or run). @throws boost::program_options::error naming the
 *  first option chute does not know or a bad value. For `sweep`, before it
 *  starts its cases. */
template <int Dim>
void check_chute_options(const std::string& program, const std::vector<std::string>& args);
extern template void check_chute_options<2>(const std::string&, const std::vector<std::string>&);
extern template void check_chute_options<3>(const std::string&, const std::vector<std::string>&);
extern template int chute_command<2>(const std::string&, const std::vector<std::string>&);
extern template int chute_command<3>(const std::string&, const std::vector<std::string>&);
extern template int analyze_command<2>(const std::string&, const std::vector<std::string>&);
extern template int analyze_command<3>(const std::string&, const std::vector<std::string>&);

}  // namespace dem::apps

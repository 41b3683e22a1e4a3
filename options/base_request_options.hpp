#pragma once
/** @file
 * @brief The options of a generated base (`--phi`, `--d`, the box, the
 *  generators' parameters, `--base-seed`), declared and read once for
 *  `base`, `chute` and the Python module's generate_base.
 */
#include <boost/program_options.hpp>

#include <ostream>

#include "core/bases/generate.hpp"

namespace dem::options {

/** @brief Declares the parameters of the generators (`--hb`, `--eta`,
 *  `--orientation`, `--mc-sweeps`, `--eps`, `--delta`, `--layers`), shared by
 *  `base` and `chute`, with the defaults of BaseRequest. */
template <int Dim>
void add_generator_options(boost::program_options::options_description& opts);

/** @brief Declares what a generated base is made of: the rows of
 *  base_request_parameters (`--phi`, `--d`, the box, `--base-seed`) and of
 *  the generators, and `--seed`, another name of `--base-seed` (`base`, and
 *  the Python module's generate_base). The type is the caller's. */
template <int Dim>
void add_request_options(boost::program_options::options_description& opts);

/** @brief The generator parameters of `vm` in `r` (type, Phi, d, box and
 *  seed are the caller's): every row of base_parameters<Dim>().
 *  @throws InputError for a choice the parameter does not have. */
template <int Dim>
void read_generator_options(const boost::program_options::variables_map& vm, BaseRequest& r);

/** @brief The options of add_request_options in `r`: both tables' rows,
 *  and `--base-seed` or its other name `--seed` (not both).
 *  @throws InputError. */
template <int Dim>
void read_request_options(const boost::program_options::variables_map& vm, BaseRequest& r);

/** @brief The generator parameters of `vm` as `name = value` lines (a
 *  `--config` file's), in the table's order. */
template <int Dim>
void print_generator_options(std::ostream& out, const boost::program_options::variables_map& vm);

extern template void add_generator_options<2>(boost::program_options::options_description&);
extern template void add_generator_options<3>(boost::program_options::options_description&);
extern template void add_request_options<2>(boost::program_options::options_description&);
extern template void add_request_options<3>(boost::program_options::options_description&);

}  // namespace dem::options

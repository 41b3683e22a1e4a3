#pragma once
/** @file
 * @brief Materials (species) and the contact properties of each species pair.
 */
#include <cmath>
#include <istream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "core/common/errors.hpp"

namespace dem {

/** @brief The contact laws (`--law`; laws/ and contact_law.hpp): Hertz–Mindlin
 *  (the paper's, the default) or the linear spring–dashpot. */
enum class ContactLaw { hertz_mindlin, linear };

/** @brief The `--law` name of `law` (its type's `name` in laws/laws.hpp). */
const char* contact_law_name(ContactLaw law);
/// `--law` on streams (the options parser, config files): the names of
/// contact_law_name(); another name fails the stream.
std::ostream& operator<<(std::ostream& out, ContactLaw law);
std::istream& operator>>(std::istream& in, ContactLaw& law);

/** @brief Elastic properties and density of a species (paper II.A defaults). */
struct Material {
  double youngs_modulus = 5e9;  ///< E, Pa
  double poisson_ratio = 0.35;  ///< nu
  double density = 2500.0;      ///< rho, kg/m^3
  /// Shear modulus G = E / (2 (1 + nu)).
  double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
};

/** @brief Contact properties of a pair of species (paper IV.B varies them
 *  between flow and base only). */
struct PairProperties {
  double restitution = 0.5;  ///< e, in (0, 1]
  double friction = 0.5;     ///< mu >= 0
  /// Tangential damping, as a fraction of the normal damping coefficient
  /// (0: none, the paper's choice).
  double tangential_damping = 0.0;
  /// Rolling resistance mu_r (0: none, the paper's choice): a torque
  /// mu_r R* |F_n| against the relative rolling (contact_law.hpp).
  double rolling_friction = 0.0;
  /// The linear law's normal stiffness k_n, N/m (laws/linear_spring_dashpot.hpp).
  double stiffness = 0.0;
  /// The linear law's tangential stiffness, a fraction of k_n (2/7: Silbert et al. 2001).
  double tangential_stiffness_ratio = 2.0 / 7.0;
};

/** @brief Species materials and the symmetric table of pair properties. */
class InteractionTable {
 public:
  /** @brief `n` species of material `m`, every pair with properties `p`. */
  InteractionTable(int n_species = 1, const Material& m = {}, const PairProperties& p = {})
      : materials_(n_species, m), pairs_(n_species * n_species, p) {}

  int n_species() const { return static_cast<int>(materials_.size()); }
  /// The contact law of every pair.
  ContactLaw law() const { return law_; }
  void set_law(ContactLaw law) { law_ = law; }
  /// The normal damping of every pair: 0, the law's own (its restitution
  /// is e at every impact speed); T > 0, the form the paper prints (section
  /// II.A, gamma_n = ln e / Delta t, with Delta t = T), a rate -ln(e)/T per
  /// unit effective mass (contact_law.hpp, normal_force()).
  double mass_damping_time() const { return mass_damping_time_; }
  void set_mass_damping_time(double t) { mass_damping_time_ = t; }
  const Material& material(int s) const { return materials_[s]; }
  const PairProperties& pair(int a, int b) const { return pairs_[a * n_species() + b]; }

  /** @throws InputError for a species not in the table. */
  void set_material(int s, const Material& m) { materials_[checked(s)] = m; }
  /** @brief Sets the properties of the pair (a, b) and (b, a).
   *  @throws InputError for a species not in the table. */
  void set_pair(int a, int b, const PairProperties& p) {
    pairs_[checked(a) * n_species() + checked(b)] = p;
    pairs_[b * n_species() + a] = p;
  }

  /** @throws InputError naming the species or pair and the bad value
   *  (the law's own checks included: laws/). */
  void validate() const;

 private:
  int checked(int s) const {
    if (s < 0 || s >= n_species())
      throw InputError("unknown species " + std::to_string(s) + " (the table has " +
                       std::to_string(n_species()) + ")");
    return s;
  }

  std::vector<Material> materials_;
  std::vector<PairProperties> pairs_;
  ContactLaw law_ = ContactLaw::hertz_mindlin;
  double mass_damping_time_ = 0.0;
};

}  // namespace dem

// One registry per axis of variation: a Boost.Mp11 type list plus the JSON names of its members (each type's
// static `name`). The same lists feed the typed tests, the benchmarks and the runtime bridge: a JSON name
// becomes a std::variant of mp_identity tags (byName), std::visit turns it into a template argument once,
// outside any loop.
#pragma once

#include <boost/mp11.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "kernels/concepts.hpp"
#include "kernels/contact/generalized_hertz.hpp"
#include "kernels/contact/hertz_liggghts.hpp"
#include "kernels/contact/linear_volume.hpp"
#include "kernels/contact/smoothed_coulomb.hpp"
#include "kernels/coupling/dummy_particles.hpp"
#include "kernels/coupling/virtual_particle.hpp"
#include "kernels/detectors/bounding_sphere.hpp"
#include "kernels/detectors/halfspace_overlap.hpp"
#include "kernels/detectors/single_plane.hpp"
#include "kernels/eos/linear.hpp"
#include "kernels/eos/tait.hpp"
#include "kernels/smoothing/cubic_spline.hpp"
#include "kernels/smoothing/quintic_spline.hpp"
#include "kernels/smoothing/wendland_c2.hpp"
#include "kernels/viscosity/artificial_liggghts.hpp"
#include "kernels/viscosity/morris.hpp"
#ifdef DEMSPH_TEST_DUMMY_VARIANT  // CMake option: a test-only kernel, appended below
                                  // (docs/adding-a-variant.md)
#include "variants/dummy_kernel.hpp"
#endif

namespace demsph::kernels {

namespace mp = boost::mp11;

// A variant is its header plus its line here: from these lists come its instantiation (reference/run), its
// axis's property suites (verification, typed over the lists), its benchmark rows and its JSON name in the
// case format and its error messages (docs/adding-a-variant.md).
using SmoothingKernels =
    mp::mp_list<CubicSpline, QuinticSpline, WendlandC2
#ifdef DEMSPH_TEST_DUMMY_VARIANT
                ,
                verification::DummyKernel  // test-only (verification/variants/dummy_kernel.hpp)
#endif
                >;
using EquationsOfState = mp::mp_list<TaitEos, LinearEos>;
using Viscosities = mp::mp_list<MorrisViscosity, ArtificialViscosityLiggghts>;
using ContactDetectors = mp::mp_list<HalfspaceOverlap, BoundingSphere, SinglePlane>;
using NormalLaws = mp::mp_list<GeneralizedHertz, LinearVolume, HertzLiggghts>;
using FrictionLaws = mp::mp_list<SmoothedCoulomb, NoFriction>;
using WallCouplings = mp::mp_list<VirtualParticleWall, WallIntegral, DummyParticleWall>;

// Every member satisfies its axis's concept (kernels/concepts.hpp), checked here once for the lists rather
// than in each header, so that a new member cannot be registered without it.
template <class T>
using IsContactDetector = mp::mp_bool<ContactDetector<T>>;
template <class T>
using IsNormalLaw = mp::mp_bool<NormalLaw<T>>;
template <class T>
using IsFrictionLaw = mp::mp_bool<FrictionLaw<T>>;
template <class T>
using IsSmoothingKernel = mp::mp_bool<SmoothingKernel<T>>;
/// A wall coupling the coupled loop can run with kernel K: the dummy particles (their own loop) or a contact
/// law.
template <class WallAndKernel>
using IsRunnableWall =
    mp::mp_bool<WallCoupling<mp::mp_first<WallAndKernel>> &&
                (std::is_same_v<mp::mp_first<WallAndKernel>, DummyParticleWall> ||
                 WallContactLaw<mp::mp_first<WallAndKernel>, mp::mp_second<WallAndKernel>>)>;
static_assert(mp::mp_all_of<ContactDetectors, IsContactDetector>::value,
              "a ContactDetectors member is no ContactDetector");
static_assert(mp::mp_all_of<NormalLaws, IsNormalLaw>::value, "a NormalLaws member is no NormalLaw");
static_assert(mp::mp_all_of<FrictionLaws, IsFrictionLaw>::value, "a FrictionLaws member is no FrictionLaw");
static_assert(mp::mp_all_of<SmoothingKernels, IsSmoothingKernel>::value,
              "a SmoothingKernels member is no SmoothingKernel");
static_assert(
    mp::mp_all_of<mp::mp_product<mp::mp_list, WallCouplings, SmoothingKernels>, IsRunnableWall>::value,
    "a WallCouplings member is neither DummyParticleWall nor a WallContactLaw for every smoothing kernel");

/// Scalar types, named like the other variants.
template <class T>
struct ScalarName;
template <>
struct ScalarName<double> {
  static constexpr std::string_view name = "double";
};
template <>
struct ScalarName<float> {
  static constexpr std::string_view name = "float";
};
using Scalars = mp::mp_list<double, float>;

template <class T>
constexpr std::string_view nameOf() {
  if constexpr (requires { T::name; })
    return T::name;
  else
    return ScalarName<T>::name;
}

/// Every combination of the axes' members, the first axis varying slowest:
/// mp_list<mp_list<A1, B1>, mp_list<A1, B2>, …>. What the run instantiations
/// (reference/run/*_instantiate.hpp) and the benchmarks iterate over, so that a new member of any axis is in
/// every combination it belongs to.
template <class... Axes>
using Combinations = mp::mp_product<mp::mp_list, Axes...>;

/// JSON names of an axis, in registry order.
template <class List>
std::vector<std::string_view> names() {
  std::vector<std::string_view> out;
  mp::mp_for_each<mp::mp_transform<mp::mp_identity, List>>(
      [&](auto tag) { out.push_back(nameOf<typename decltype(tag)::type>()); });
  return out;
}

/// std::variant<mp_identity<T>...> over an axis.
template <class List>
using Choice = mp::mp_rename<mp::mp_transform<mp::mp_identity, List>, std::variant>;

/// The tag of the axis member called `name`; std::invalid_argument listing the names otherwise.
template <class List>
Choice<List> byName(std::string_view name) {
  std::optional<Choice<List>> found;
  mp::mp_for_each<mp::mp_transform<mp::mp_identity, List>>([&](auto tag) {
    if (nameOf<typename decltype(tag)::type>() == name) found = tag;
  });
  if (found) return *found;
  std::string allowed;
  for (std::string_view n : names<List>())
    allowed += (allowed.empty() ? "\"" : ", \"") + std::string(n) + "\"";
  throw std::invalid_argument("expected one of " + allowed + ", found \"" + std::string(name) + "\"");
}

}  // namespace demsph::kernels

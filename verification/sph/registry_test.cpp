// The registry (kernels/registry.hpp): one Boost.Mp11 type list per axis, the JSON names of its members in
// registry order, and the runtime bridge byName: name → std::variant of mp_identity tags → std::visit.
// The expected names are the JSON vocabulary of the case files; byName must round-trip each of them to
// exactly its type, and reject anything else with a message that lists the allowed names and repeats the one
// found.
#include "kernels/registry.hpp"

#include <gtest/gtest.h>

#include <boost/mp11.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

namespace demsph::verification {
namespace {

namespace k = demsph::kernels;
namespace mp = boost::mp11;
using Names = std::vector<std::string_view>;

TEST(Registry, ListsTheJsonNamesOfEveryAxisInOrder) {
#ifdef DEMSPH_TEST_DUMMY_VARIANT  // the test-only kernel of verification/variants/dummy_kernel.hpp, appended
  EXPECT_EQ(k::names<k::SmoothingKernels>(),
            (Names{"cubic_spline", "quintic_spline", "wendland_c2", "dummy_kernel"}));
#else
  EXPECT_EQ(k::names<k::SmoothingKernels>(), (Names{"cubic_spline", "quintic_spline", "wendland_c2"}));
#endif
  EXPECT_EQ(k::names<k::EquationsOfState>(), (Names{"tait", "linear"}));
  EXPECT_EQ(k::names<k::Viscosities>(), (Names{"morris", "artificial_liggghts"}));
  EXPECT_EQ(k::names<k::Scalars>(), (Names{"double", "float"}));
}

/// byName(nameOf<T>()) holds mp_identity<T> and no other alternative, for every T of the axis; the variant
/// index equals T's position in the list.
template <class List>
void expectRoundTrip() {
  std::size_t position = 0;
  mp::mp_for_each<mp::mp_transform<mp::mp_identity, List>>([&](auto tag) {
    using T = typename decltype(tag)::type;
    const std::string_view name = k::nameOf<T>();
    const auto choice = k::byName<List>(name);
    EXPECT_EQ(choice.index(), position) << name;
    const bool sameType =
        std::visit([](auto chosen) { return std::is_same_v<typename decltype(chosen)::type, T>; }, choice);
    EXPECT_TRUE(sameType) << name;
    ++position;
  });
  EXPECT_EQ(position, mp::mp_size<List>::value);
}

TEST(Registry, ByNameRoundTripsEveryNameToItsType) {
  expectRoundTrip<k::SmoothingKernels>();
  expectRoundTrip<k::EquationsOfState>();
  expectRoundTrip<k::Viscosities>();
  expectRoundTrip<k::Scalars>();
  // And the types are the ones the names promise (not only self-consistent).
  EXPECT_TRUE(
      std::holds_alternative<mp::mp_identity<k::WendlandC2>>(k::byName<k::SmoothingKernels>("wendland_c2")));
  EXPECT_TRUE(
      std::holds_alternative<mp::mp_identity<k::LinearEos>>(k::byName<k::EquationsOfState>("linear")));
  EXPECT_TRUE(
      std::holds_alternative<mp::mp_identity<k::MorrisViscosity>>(k::byName<k::Viscosities>("morris")));
  EXPECT_TRUE(std::holds_alternative<mp::mp_identity<float>>(k::byName<k::Scalars>("float")));
}

/// byName<List>(bad) throws std::invalid_argument; its message contains every allowed name (quoted) and the
/// bad one.
template <class List>
void expectRejected(std::string_view bad) {
  try {
    (void)k::byName<List>(bad);
    ADD_FAILURE() << "byName accepted \"" << bad << "\"";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    for (std::string_view allowed : k::names<List>())
      EXPECT_NE(message.find("\"" + std::string(allowed) + "\""), std::string::npos)
          << "allowed name " << allowed << " missing from: " << message;
    EXPECT_NE(message.find("\"" + std::string(bad) + "\""), std::string::npos)
        << "name found missing from: " << message;
  }
}

// Unknown names, including near misses that a prefix, case-insensitive or trimming match would accept.
TEST(Registry, ByNameRejectsUnknownNamesListingTheAllowedOnes) {
  for (std::string_view bad : {"gaussian", "cubic", "Cubic_Spline", "cubic_spline ", "", "cubic_splines"})
    expectRejected<k::SmoothingKernels>(bad);
  for (std::string_view bad : {"tait7", "Linear", "ideal_gas"}) expectRejected<k::EquationsOfState>(bad);
  for (std::string_view bad : {"artificial", "morris1997"}) expectRejected<k::Viscosities>(bad);
  for (std::string_view bad : {"long double", "fp32", "doubles"}) expectRejected<k::Scalars>(bad);
}

}  // namespace
}  // namespace demsph::verification

#pragma once
/** @file
 * @brief The dimensions every typed test runs over, and their names.
 */
#include <gtest/gtest.h>

#include <string>
#include <type_traits>

namespace dem::testing {

using Dims = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;

struct DimNames {
  template <class T>
  static std::string GetName(int) {
    return T::value == 2 ? "2D" : "3D";
  }
};

}  // namespace dem::testing

/// A typed test suite `Name` over Dims (2D and 3D, named so): its
/// TYPED_TESTs read the dimension as `TypeParam::value`.
#define DEM_TYPED_SUITE(Name)                        \
  template <class D>                                 \
  class Name : public ::testing::Test {};            \
  TYPED_TEST_SUITE(Name, ::dem::testing::Dims, ::dem::testing::DimNames)

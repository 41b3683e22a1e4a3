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

#pragma once
// A check for Options::isValid(): a default Options is valid, and one changed field makes it invalid with a
// reason that names the field.

#include <gtest/gtest.h>

#include <functional>
#include <string>

namespace hnav::testing {

/// Applies `change` to a default T and expects isValid() to fail with a reason that names `field`.
template <class T>
void expectRejected(const std::function<void(T&)>& change, const std::string& field) {
  T options;
  std::string why;
  ASSERT_TRUE(options.isValid(&why)) << "defaults: " << why;
  change(options);
  EXPECT_FALSE(options.isValid(&why)) << field;
  EXPECT_NE(why.find(field), std::string::npos) << field << ": " << why;
}

}  // namespace hnav::testing

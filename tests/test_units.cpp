#include <gtest/gtest.h>

#include "io/units.hpp"

using namespace rockdem::io;

TEST(Units, ConvertsToSi) {
  EXPECT_DOUBLE_EQ(parse_quantity_as("18.69 GPa", dim::kPressure), 18.69e9);
  EXPECT_DOUBLE_EQ(parse_quantity_as("0.5 mm", dim::kLength), 0.5e-3);
  EXPECT_DOUBLE_EQ(parse_quantity_as("5.4e6 N/m", dim::kStiffness), 5.4e6);
  EXPECT_NEAR(parse_quantity_as("2650 kg/m^3", dim::kDensity), 2650.0, 1e-9);
  EXPECT_NEAR(parse_quantity_as("2.65 g/cm^3", dim::kDensity), 2650.0, 1e-9);
  EXPECT_DOUBLE_EQ(parse_quantity_as("86 N", dim::kForce), 86.0);
  EXPECT_DOUBLE_EQ(parse_quantity_as("1 1/s", dim::kRate), 1.0);
  EXPECT_DOUBLE_EQ(parse_quantity_as("2 %", dim::kNone), 0.02);
  EXPECT_DOUBLE_EQ(parse_quantity_as("3 ms", dim::kTime), 3e-3);
  EXPECT_DOUBLE_EQ(parse_quantity_as("127 MPa", dim::kPressure), 127e6);
  EXPECT_NEAR(parse_quantity_as("17 in", dim::kLength), 0.4318, 1e-12);
}

TEST(Units, BareNumbersAreSi) {
  EXPECT_DOUBLE_EQ(parse_quantity_as("5.4e6", dim::kStiffness), 5.4e6);
  EXPECT_DOUBLE_EQ(parse_quantity_as("-2", dim::kLength), -2.0);
}

TEST(Units, WrongDimensionIsAnError) {
  try {
    parse_quantity_as("0.5 mm", dim::kForce);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("length"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("force"), std::string::npos);
  }
  EXPECT_THROW(parse_quantity_as("5 GPa", dim::kStiffness), std::invalid_argument);
}

TEST(Units, MalformedInputIsAnError) {
  EXPECT_THROW(parse_quantity("abc"), std::invalid_argument);
  EXPECT_THROW(parse_quantity("5 furlongs"), std::invalid_argument);
  EXPECT_THROW(parse_quantity("5 m^x"), std::invalid_argument);
  EXPECT_THROW(parse_quantity("5 N//m"), std::invalid_argument);
}

// An exponent near INT_MAX used to overflow the dimension counts (undefined behaviour).
TEST(Units, HugeExponentIsAnError) {
  EXPECT_NO_THROW(parse_quantity("5 m^12"));
  EXPECT_THROW(parse_quantity("5 N^2147483647"), std::invalid_argument);
  EXPECT_THROW(parse_quantity("5 m/s^-2147483648"), std::invalid_argument);
  EXPECT_THROW(parse_quantity("5 m^13"), std::invalid_argument);
}

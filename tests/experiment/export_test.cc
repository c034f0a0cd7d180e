#include <gtest/gtest.h>
TEST(Placeholder, export_test) { SUCCEED(); }

#include <gtest/gtest.h>
TEST(Placeholder, report_html_test) { SUCCEED(); }

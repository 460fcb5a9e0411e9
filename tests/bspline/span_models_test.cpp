#include <gtest/gtest.h>
#include <sipline/bspline.hpp>

// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRemeshEdgeSet.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <set>

namespace
{
std::uint64_t Key(std::uint64_t a, std::uint64_t b)
{
  return (a << 32) ^ b;
}
}

TEST(RemeshEdgeSet, InsertEraseAndContainsAgreeWithStdSet)
{
  // Few distinct keys and many operations: long probe runs, erasures in the
  // middle of runs, growth while keys are there, keys inserted again.
  std::mt19937 random(7);
  std::uniform_int_distribution<std::uint64_t> id(0, 40);
  std::uniform_int_distribution<int> operation(0, 2);
  vtkRemeshEdgeSet set;
  std::set<std::uint64_t> reference;
  for (int step = 0; step < 200000; ++step)
  {
    const std::uint64_t key = Key(id(random), id(random));
    switch (operation(random))
    {
      case 0:
        ASSERT_EQ(set.Insert(key), reference.insert(key).second);
        break;
      case 1:
        ASSERT_EQ(set.Erase(key), reference.erase(key) > 0);
        break;
      default:
        ASSERT_EQ(set.Contains(key), reference.count(key) > 0);
    }
    ASSERT_EQ(set.Size(), reference.size());
  }
  for (std::uint64_t a = 0; a <= 40; ++a)
  {
    for (std::uint64_t b = 0; b <= 40; ++b)
    {
      EXPECT_EQ(set.Contains(Key(a, b)), reference.count(Key(a, b)) > 0);
    }
  }
}

TEST(RemeshEdgeSet, EmptySetHoldsNothing)
{
  vtkRemeshEdgeSet set;
  EXPECT_FALSE(set.Contains(0));
  EXPECT_FALSE(set.Erase(0));
  EXPECT_EQ(set.Size(), 0u);
  set.Reserve(1000);
  EXPECT_FALSE(set.Contains(Key(1, 2)));
  EXPECT_TRUE(set.Insert(0));
  EXPECT_TRUE(set.Contains(0));
}

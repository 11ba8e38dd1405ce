// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRemeshEdgeSet
 * @brief a set of 64-bit edge keys in one flat table (open addressing).
 *
 * The front and the edge swaps ask "is this edge already there?" several
 * times per triangle they make or test. std::unordered_set allocates a node
 * per key and costs a cache miss per lookup; this table keeps the keys in one
 * vector, probes linearly from a multiplicative hash and deletes by shifting
 * the following keys back (no tombstones), so lookups stay short after many
 * erasures. The key with all bits set marks an empty slot and cannot be
 * stored (edge keys are built from two 32-bit point ids, never both ~0).
 *
 * Cost: insert, erase and lookup are O(1) expected; the table doubles when
 * it is half full.
 */
#ifndef vtkRemeshEdgeSet_h
#define vtkRemeshEdgeSet_h

#include <cstddef> // for std::size_t
#include <cstdint> // for std::uint64_t
#include <vector>  // for std::vector

class vtkRemeshEdgeSet
{
public:
  /// The key of the undirected edge between two point ids (each below 2^32).
  static std::uint64_t UndirectedKey(std::int64_t a, std::int64_t b)
  {
    const auto low = static_cast<std::uint64_t>(a < b ? a : b);
    const auto high = static_cast<std::uint64_t>(a < b ? b : a);
    return (low << 32) | high;
  }

  /// Adds `key`; false if it was there already.
  bool Insert(std::uint64_t key)
  {
    if (2 * (this->Count + 1) > this->Slots.size())
    {
      this->Grow();
    }
    std::size_t slot = this->Home(key);
    while (this->Slots[slot] != Empty)
    {
      if (this->Slots[slot] == key)
      {
        return false;
      }
      slot = (slot + 1) & (this->Slots.size() - 1);
    }
    this->Slots[slot] = key;
    ++this->Count;
    return true;
  }

  /// True if `key` is in the set.
  bool Contains(std::uint64_t key) const
  {
    if (this->Count == 0)
    {
      return false;
    }
    for (std::size_t slot = this->Home(key); this->Slots[slot] != Empty;
         slot = (slot + 1) & (this->Slots.size() - 1))
    {
      if (this->Slots[slot] == key)
      {
        return true;
      }
    }
    return false;
  }

  /// Removes `key`; false if it was not there.
  bool Erase(std::uint64_t key)
  {
    if (this->Count == 0)
    {
      return false;
    }
    const std::size_t mask = this->Slots.size() - 1;
    std::size_t slot = this->Home(key);
    while (this->Slots[slot] != key)
    {
      if (this->Slots[slot] == Empty)
      {
        return false;
      }
      slot = (slot + 1) & mask;
    }
    // Backward shift: a later key of the same probe run moves into the hole
    // unless its home lies cyclically after the hole (it would not be found).
    std::size_t hole = slot;
    for (std::size_t next = (hole + 1) & mask; this->Slots[next] != Empty; next = (next + 1) & mask)
    {
      const std::size_t home = this->Home(this->Slots[next]);
      if (((next - home) & mask) >= ((next - hole) & mask))
      {
        this->Slots[hole] = this->Slots[next];
        hole = next;
      }
    }
    this->Slots[hole] = Empty;
    --this->Count;
    return true;
  }

  std::size_t Size() const { return this->Count; }

  /// Room for `count` keys without growing.
  void Reserve(std::size_t count)
  {
    while (2 * count > this->Slots.size())
    {
      this->Grow();
    }
  }

private:
  static constexpr std::uint64_t Empty = ~static_cast<std::uint64_t>(0);
  std::vector<std::uint64_t> Slots;
  std::size_t Count = 0;
  int Shift = 64;

  std::size_t Home(std::uint64_t key) const
  {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> this->Shift);
  }

  void Grow()
  {
    const std::size_t size = this->Slots.empty() ? 64 : 2 * this->Slots.size();
    std::vector<std::uint64_t> old(size, Empty);
    old.swap(this->Slots);
    this->Shift = 64;
    for (std::size_t n = size; n > 1; n >>= 1)
    {
      --this->Shift;
    }
    for (std::uint64_t key : old)
    {
      if (key != Empty)
      {
        std::size_t slot = this->Home(key);
        while (this->Slots[slot] != Empty)
        {
          slot = (slot + 1) & (size - 1);
        }
        this->Slots[slot] = key;
      }
    }
  }
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshEdgeSet.h

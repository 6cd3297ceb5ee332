// How much memory this process may still allocate, for the checks that must come before a library that
// cannot fail gracefully when memory runs out (Mesa dies of a signal when an allocation inside it fails): the
// picture's buffers, the geometry uploaded to GL. Includes no GL header.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace continuum::render {

/// How many bytes this process may still allocate: what its address-space limit (ulimit -v) leaves beside
/// what it has mapped, and no more than the memory the system has available (/proc/meminfo's MemAvailable).
/// The largest std::uint64_t when neither says.
std::uint64_t allocatableBytes();

/// Whether this process runs under an address-space limit (RLIMIT_AS, ulimit -v). Under one, every mapping
/// counts, even address space reserved and never touched (each thread's stack and malloc arena), and a
/// library that maps memory as it starts (Mesa) may die of a signal when the limit is reached.
bool addressSpaceLimited();

/// Bytes in gigabytes, as the messages print them ("%.2g GB").
std::string gigabytes(std::uint64_t bytes);

}  // namespace continuum::render

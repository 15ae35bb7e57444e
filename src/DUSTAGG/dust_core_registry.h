// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
/* -*- c++ -*- ----------------------------------------------------------
   DUSTAGG: contact mechanics of micron-sized dust aggregates for LAMMPS.

   The registry of contact laws: one line per law, the one place that names them.  From these lines come the
   keyword values of pair_style dust/jkr (normal, damping, rolling_law) and the error listing them, the history
   block each law needs, the dispatch from the index chosen at parse time to the law's type (the templates of the
   CPU pair, the wall fix and the Kokkos styles are instantiated from it, once per run), the Kokkos instantiation
   files (CMakeLists.txt reads the X(...) lines below) and the test that every law is accepted and documented
   (tests/test_registry_lammps.cpp).  Recipe: dust_contact_core.h, "How to add a law".
   Part of the device-agnostic contact core: include dust_contact_core.h, not this file.
------------------------------------------------------------------------- */

#ifndef DUSTAGG_DUST_CORE_REGISTRY_H
#define DUSTAGG_DUST_CORE_REGISTRY_H

#include "dust_core_damping.h"
#include "dust_core_events.h"
#include "dust_core_normal.h"
#include "dust_core_tangential.h"

#include <string>

/* One line per law: X(struct, keyword, doubles of its own history block).  The position in the list is the law's
   index, stored in restart files: append new laws at the end, never reorder.  Keep each entry on one line of the
   form "  X(Struct, "keyword", n)" (CMakeLists.txt reads them). */
// clang-format off
#define DUSTAGG_NORMAL_LAWS(X) \
  X(NormalJKR, "jkr", 1) \
  X(NormalDMT, "dmt", 1)

#define DUSTAGG_DAMPING_LAWS(X) \
  X(DampingNone, "none", 0) \
  X(DampingConstant, "constant", 4) \
  X(DampingViscoelastic, "viscoelastic", 4)

#define DUSTAGG_ROLLING_LAWS(X) \
  X(RollingPointer, "pointer", 0)
// clang-format on

namespace DustAgg {
namespace Registry {

struct LawEntry {
  const char *name;    // keyword value
  int history;         // doubles of the law's history block
};

#define DUSTAGG_LAW_ENTRY(S, NAME, HIST) {NAME, HIST},
constexpr LawEntry normal_laws[] = {DUSTAGG_NORMAL_LAWS(DUSTAGG_LAW_ENTRY)};
constexpr LawEntry damping_laws[] = {DUSTAGG_DAMPING_LAWS(DUSTAGG_LAW_ENTRY)};
constexpr LawEntry rolling_laws[] = {DUSTAGG_ROLLING_LAWS(DUSTAGG_LAW_ENTRY)};
#undef DUSTAGG_LAW_ENTRY
constexpr int NNORMAL = sizeof(normal_laws) / sizeof(normal_laws[0]);
constexpr int NDAMPING = sizeof(damping_laws) / sizeof(damping_laws[0]);
constexpr int NROLLING = sizeof(rolling_laws) / sizeof(rolling_laws[0]);

// the evaluators' history blocks: for a normal law the elastic force of the last event step (one double at
// EVENT_SLOT, right after the flag; dust_core_events.h), none for a rolling law (the pointers belong to the
// channels), the damping block (delta, ddelta, F_d, F of the last step) for an enabled damping law
#define DUSTAGG_CHECK_NORMAL(S, NAME, HIST) \
  static_assert(HIST == 1 && EVENT_SLOT == 1, #S ": the normal-law block is the event force, right after the flag");
#define DUSTAGG_CHECK_DAMPING(S, NAME, HIST) \
  static_assert(HIST == (S::enabled ? 4 : 0), #S ": the damping block is 4 doubles when enabled, else none");
#define DUSTAGG_CHECK_ROLLING(S, NAME, HIST) static_assert(HIST == 0, #S ": rolling uses the channel's pointers");
DUSTAGG_NORMAL_LAWS(DUSTAGG_CHECK_NORMAL)
DUSTAGG_DAMPING_LAWS(DUSTAGG_CHECK_DAMPING)
DUSTAGG_ROLLING_LAWS(DUSTAGG_CHECK_ROLLING)
#undef DUSTAGG_CHECK_NORMAL
#undef DUSTAGG_CHECK_DAMPING
#undef DUSTAGG_CHECK_ROLLING

// a law's history doubles as a compile-time constant of its struct (the kernels' layout, contact_layout)
template <class Law> struct LawHistory;
#define DUSTAGG_LAW_HISTORY(S, NAME, HIST) \
  template <> struct LawHistory<S> { \
    static constexpr int value = HIST; \
  };
DUSTAGG_NORMAL_LAWS(DUSTAGG_LAW_HISTORY)
DUSTAGG_DAMPING_LAWS(DUSTAGG_LAW_HISTORY)
DUSTAGG_ROLLING_LAWS(DUSTAGG_LAW_HISTORY)
#undef DUSTAGG_LAW_HISTORY

// index of a keyword value in a law list, -1 if it is not registered
template <int N> inline int find_law(const LawEntry (&laws)[N], const std::string &name)
{
  for (int k = 0; k < N; ++k)
    if (name == laws[k].name) return k;
  return -1;
}

// "a, b or c": the registered keyword values, for error messages
template <int N> inline std::string law_names(const LawEntry (&laws)[N])
{
  std::string s;
  for (int k = 0; k < N; ++k) s += std::string(k == 0 ? "" : (k == N - 1 ? " or " : ", ")) + laws[k].name;
  return s;
}

/* Call f(Law{}) for the law of a list index (checked at parse time; an index out of range gets the first law),
   and return what f returns.  Host side: chosen once per call, outside all loops. */
#define DUSTAGG_LAW_CASE(S, NAME, HIST) \
  if (law == k++) return f(S{});
template <class F> inline decltype(auto) with_normal_law(int law, F &&f)
{
  int k = 0;
  DUSTAGG_NORMAL_LAWS(DUSTAGG_LAW_CASE)
  return f(NormalJKR{});
}
template <class F> inline decltype(auto) with_damping_law(int law, F &&f)
{
  int k = 0;
  DUSTAGG_DAMPING_LAWS(DUSTAGG_LAW_CASE)
  return f(DampingNone{});
}
template <class F> inline decltype(auto) with_rolling_law(int law, F &&f)
{
  int k = 0;
  DUSTAGG_ROLLING_LAWS(DUSTAGG_LAW_CASE)
  return f(RollingPointer{});
}
#undef DUSTAGG_LAW_CASE

}    // namespace Registry

/* Call f(Normal{}, Damping{}, Rolling{}) for the laws of pair dust/jkr (registry indices), chosen once per call:
   the kernels of the pair, the wall fix and the Kokkos styles are templates over the three laws. */
template <class F> inline void dispatch_laws(int normal, int damping, int rolling, F &&f)
{
  Registry::with_normal_law(normal, [&](auto n) {
    Registry::with_damping_law(damping, [&](auto d) {
      Registry::with_rolling_law(rolling, [&](auto r) { f(n, d, r); });
    });
  });
}

/* The same with the event scheme (0 located, 1 step: pair_style dust/jkr events): the step scheme is the normal
   law wrapped in EventsStep<> (dust_core_events.h), so the scheme is a template argument chosen with the laws. */
template <class F> inline void dispatch_laws(int normal, int damping, int rolling, int events, F &&f)
{
  dispatch_laws(normal, damping, rolling, [&](auto n, auto d, auto r) {
    if (events == 0) f(n, d, r);
    else f(EventsStep<decltype(n)>{}, d, r);
  });
}

}    // namespace DustAgg

#endif

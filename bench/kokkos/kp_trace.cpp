// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
// A minimal Kokkos Tools library (ours, no Kokkos headers needed) for the GPU profile of issue 5: per kernel name
// the number of launches and the host time between begin and end, and per (destination, source, view) the number
// of deep copies, their bytes and time.  Under CUDA_LAUNCH_BLOCKING=1 a kernel's begin..end is its run time.
//
//   g++ -O2 -shared -fPIC -o kp_trace.so bench/kokkos/kp_trace.cpp
//   KOKKOS_TOOLS_LIBS=$PWD/kp_trace.so KP_TRACE_OUT=trace.txt CUDA_LAUNCH_BLOCKING=1 lmp -k on g 1 -sf kk ...
//
// Kernels are keyed by kind and name ("for: ...", "reduce: ...", "scan: ..."); DualView syncs that copy (the
// ones Kokkos reports: on a backend whose host and device share memory none copies, and none is reported) and
// DualView modify marks are counted per label and side.  The report is written at Kokkos::finalize; with
// KP_TRACE_CSV=file also as CSV rows (category,context,name,count,seconds,bytes) for scripts (launch_counts.py):
// the context of an event is the innermost profiling region open (Kokkos::Profiling::pushRegion, which DUSTAGG's
// Kokkos styles push around their per-step work), else "after:" and the last kernel launched before it.
// KP_TRACE_NO_GLOBAL_FENCE=1 asks Kokkos not to fence around every kernel for the tool (its default for tools),
// so that the fences counted are the program's own; kernel times are then launch times on an asynchronous device.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <tuple>
#include <vector>
#include <algorithm>

namespace {
using clk = std::chrono::steady_clock;
struct Stat {
  long n = 0;
  double s = 0.0;
  double bytes = 0.0;
};
std::map<std::string, Stat> kernels, copies, fences, dv_syncs, dv_modifies;
std::vector<std::pair<uint64_t, clk::time_point>> open_kernels;
std::vector<std::string> names;    // kernel id -> name
std::string copy_key;
clk::time_point copy_t0, fence_t0, t_start;
std::string fence_name;
std::vector<std::string> regions;    // open profiling regions
std::string last_kernel = "(none)";
// per (category, context, name) for the CSV
std::map<std::tuple<std::string, std::string, std::string>, Stat> ctx_stats;

std::string context()
{
  return regions.empty() ? "after:" + last_kernel : regions.back();
}

Stat &ctx(const char *category, const std::string &name)
{
  return ctx_stats[std::make_tuple(std::string(category), context(), name)];
}

std::string shorten(const char *s)
{
  std::string n(s ? s : "?");
  if (n.size() > 110) n = n.substr(0, 80) + "..." + n.substr(n.size() - 27);
  return n;
}

void begin(const char *kind, const char *name, uint64_t *kid)
{
  names.push_back(std::string(kind) + (name ? name : "?"));
  *kid = names.size() - 1;
  ctx("kernel", names.back()).n++;
  last_kernel = names.back();
  open_kernels.emplace_back(*kid, clk::now());
}

void end(uint64_t kid)
{
  const auto t1 = clk::now();
  for (auto it = open_kernels.rbegin(); it != open_kernels.rend(); ++it)
    if (it->first == kid) {
      Stat &st = kernels[names[kid]];
      st.n++;
      st.s += std::chrono::duration<double>(t1 - it->second).count();
      open_kernels.erase(std::next(it).base());
      return;
    }
}

void report(FILE *f, const char *title, const std::map<std::string, Stat> &m, bool with_bytes)
{
  std::vector<std::pair<std::string, Stat>> v(m.begin(), m.end());
  std::sort(v.begin(), v.end(), [](const auto &a, const auto &b) { return a.second.s > b.second.s; });
  double tot = 0.0;
  for (auto &e : v) tot += e.second.s;
  fprintf(f, "== %s: %zu names, %.6f s in all\n", title, v.size(), tot);
  fprintf(f, "%12s %10s %12s %14s  %s\n", "seconds", "count", "us/call", with_bytes ? "MB" : "", "name");
  for (auto &e : v)
    fprintf(f, "%12.6f %10ld %12.2f %14.3f  %s\n", e.second.s, e.second.n, 1e6 * e.second.s / e.second.n,
            e.second.bytes / 1e6, shorten(e.first.c_str()).c_str());
}
std::string quoted(const std::string &n)    // CSV field: quoted, inner quotes doubled
{
  std::string q = "\"";
  for (char c : n) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}
}    // namespace

struct SpaceHandle {
  char name[64];
};

extern "C" {
void kokkosp_init_library(const int, const uint64_t, const uint32_t, void *) { t_start = clk::now(); }

void kokkosp_finalize_library()
{
  const char *fn = getenv("KP_TRACE_OUT");
  FILE *f = fn ? fopen(fn, "w") : stderr;
  if (!f) f = stderr;
  fprintf(f, "kp_trace: %.3f s between Kokkos initialize and finalize\n",
          std::chrono::duration<double>(clk::now() - t_start).count());
  report(f, "kernels (parallel_for/reduce/scan)", kernels, false);
  report(f, "deep copies (dst <- src : view)", copies, true);
  report(f, "fences", fences, false);
  report(f, "DualView syncs that copied (side <- : label)", dv_syncs, false);
  report(f, "DualView modify marks (side : label)", dv_modifies, false);
  if (f != stderr) fclose(f);
  if (const char *cn = getenv("KP_TRACE_CSV")) {
    if (FILE *c = fopen(cn, "w")) {
      fprintf(c, "category,context,name,count,seconds,bytes\n");
      for (auto &e : ctx_stats)
        fprintf(c, "%s,%s,%s,%ld,%.9g,%.17g\n", std::get<0>(e.first).c_str(), quoted(std::get<1>(e.first)).c_str(),
                quoted(std::get<2>(e.first)).c_str(), e.second.n, e.second.s, e.second.bytes);
      fclose(c);
    }
  }
}

void kokkosp_begin_parallel_for(const char *name, const uint32_t, uint64_t *kid) { begin("for: ", name, kid); }
void kokkosp_end_parallel_for(const uint64_t kid) { end(kid); }
void kokkosp_begin_parallel_reduce(const char *name, const uint32_t, uint64_t *kid) { begin("reduce: ", name, kid); }
void kokkosp_end_parallel_reduce(const uint64_t kid) { end(kid); }
void kokkosp_begin_parallel_scan(const char *name, const uint32_t, uint64_t *kid) { begin("scan: ", name, kid); }
void kokkosp_end_parallel_scan(const uint64_t kid) { end(kid); }

void kokkosp_begin_deep_copy(SpaceHandle dst, const char *dst_name, const void *, SpaceHandle src,
                             const char *src_name, const void *, uint64_t size)
{
  copy_key = std::string(dst.name) + " <- " + src.name + " : " + (dst_name && *dst_name ? dst_name : (src_name ? src_name : "?"));
  Stat &st = copies[copy_key];
  st.bytes += double(size);
  Stat &sc = ctx("deep_copy", copy_key);
  sc.n++;
  sc.bytes += double(size);
  copy_t0 = clk::now();
}

void kokkosp_end_deep_copy()
{
  Stat &st = copies[copy_key];
  st.n++;
  st.s += std::chrono::duration<double>(clk::now() - copy_t0).count();
}

void kokkosp_begin_fence(const char *name, const uint32_t, uint64_t *fid)
{
  fence_name = name ? name : "?";
  ctx("fence", fence_name).n++;
  *fid = 0;
  fence_t0 = clk::now();
}

void kokkosp_end_fence(const uint64_t)
{
  Stat &st = fences[fence_name];
  st.n++;
  st.s += std::chrono::duration<double>(clk::now() - fence_t0).count();
}

// a DualView sync that copied (is_device: to the device) and a modify mark (is_device: the device side)
void kokkosp_dual_view_sync(const char *label, const void *const, bool is_device)
{
  const std::string k = std::string(is_device ? "device <- host : " : "host <- device : ") + (label ? label : "?");
  dv_syncs[k].n++;
  ctx("dualview_sync", k).n++;
}

void kokkosp_dual_view_modify(const char *label, const void *const, bool is_device)
{
  const std::string k = std::string(is_device ? "device : " : "host : ") + (label ? label : "?");
  dv_modifies[k].n++;
  ctx("dualview_modify", k).n++;
}

void kokkosp_push_profile_region(const char *name) { regions.emplace_back(name ? name : "?"); }
void kokkosp_pop_profile_region()
{
  if (!regions.empty()) regions.pop_back();
}

struct Kokkos_Tools_ToolSettings {
  bool requires_global_fencing;
  bool padding[255];
};
void kokkosp_request_tool_settings(const uint32_t, Kokkos_Tools_ToolSettings *settings)
{
  const char *e = getenv("KP_TRACE_NO_GLOBAL_FENCE");
  settings->requires_global_fencing = !(e && *e == '1');
}
}

// Ipopt's CPU and system clocks inside the Ipopt module (CMakeLists.txt links
// it with --wrap for Ipopt::CpuTime and Ipopt::SysTime).
//
// Ipopt 3.11 reads both with getrusage, a system call, at the start and the
// end of every timed task, and as arguments of log lines it does not print:
// 554 calls in the 7 iterations of the 16-knot start-up plan, about 1 ms of a
// 17 ms process on the reference machine. In the module Ipopt::CpuTime() is
// the steady clock (read through the vDSO, no system call) and
// Ipopt::SysTime() is 0. What changes: Ipopt's own timing statistics (its
// "CPU secs" at print_level >= 5) report the wall time of the solve, and
// Ipopt's max_cpu_time (not set by yieldtrack; settable in an ipopt.opt file)
// limits the wall time, which for a single-threaded solve is never shorter
// than its CPU time. yieldtrack's reported solve time is measured outside
// Ipopt and is unaffected.
#include <chrono>

extern "C" {
double __wrap__ZN5Ipopt7CpuTimeEv();
double __wrap__ZN5Ipopt7SysTimeEv();
}

double __wrap__ZN5Ipopt7CpuTimeEv() {  // Ipopt::CpuTime()
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double __wrap__ZN5Ipopt7SysTimeEv() { return 0.0; }  // Ipopt::SysTime()

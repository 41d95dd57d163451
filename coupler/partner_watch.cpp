#include "coupler/partner_watch.hpp"

#include <mpi.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <string>

namespace urosim::coupler {

namespace {

// A signal handler reaches only static storage: the message is made once, before any signal,
// and the flag tells the handler that this side is the one aborting (it says nothing then).
char g_message[160];
volatile std::sig_atomic_t g_aborting = 0;

extern "C" void on_stop(int signal) {
  if (!g_aborting) {
    // Only async-signal-safe calls here: write and _exit.
    char digits[4] = {0, 0, 0, 0};
    int n = 0;
    for (int s = signal; s > 0 && n < 3; s /= 10)
      ++n;
    for (int i = n - 1, s = signal; i >= 0; --i, s /= 10)
      digits[i] = static_cast<char>('0' + s % 10);
    const char* parts[] = {g_message, " (signal ", digits, ")\n"};
    for (const char* p : parts)
      if (write(STDERR_FILENO, p, std::strlen(p)) < 0) break;
  }
  _exit(4);
}

}  // namespace

void watch_partner(Role role) {
  const std::string me = role_name(role);
  const std::string other = role_name(role == Role::kFluid ? Role::kSolid : Role::kFluid);
  const std::string line = me + ": error: stopped by the launcher: the partner program, the " +
                           other + ", failed or died; see its message";
  std::strncpy(g_message, line.c_str(), sizeof(g_message) - 1);
  struct sigaction action {};
  action.sa_handler = on_stop;
  sigemptyset(&action.sa_mask);
  for (const int s : {SIGTERM, SIGINT, SIGHUP})
    sigaction(s, &action, nullptr);
}

void abort_job(int status) {
  g_aborting = 1;
  MPI_Abort(MPI_COMM_WORLD, status);
  _exit(status);
}

}  // namespace urosim::coupler

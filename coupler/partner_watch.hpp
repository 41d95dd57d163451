#pragma once
/// A coupled run never waits on a dead partner (ARCHITECTURE.md, protocol 5). A side that fails
/// writes its summary and aborts the job; one that is killed (SIGKILL) makes the launcher end
/// the job. Either way the launcher stops the other side with SIGTERM, and the handler installed
/// here says, in one line, that its partner is gone, and exits non-zero at once: the blocking
/// exchange it sat in is never left to time out.
#include "coupler/partner.hpp"

namespace urosim::coupler {

/// Installs the handler for SIGTERM, SIGINT and SIGHUP: "fluid: error: stopped (signal 15): the
/// partner program, the solid, failed or died; see its message", exit status 4.
void watch_partner(Role role);

/// Ends the whole job with `status` after this side has written its summary and error: the
/// partner is stopped by the launcher (its handler names this side). Never returns.
[[noreturn]] void abort_job(int status);

}  // namespace urosim::coupler

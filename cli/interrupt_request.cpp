#include "interrupt_request.hpp"

#include <csignal>

namespace benderlab::cli {
namespace {

// A signal handler may only store to a volatile sig_atomic_t.
volatile std::sig_atomic_t received_signal = 0;

extern "C" void note_signal(int signal_number) {
  received_signal = signal_number;
  std::signal(signal_number, SIG_DFL); // the next one kills
}

} // namespace

InterruptRequest::InterruptRequest() {
  received_signal = 0;
  previous_int_ = std::signal(SIGINT, note_signal);
  previous_term_ = std::signal(SIGTERM, note_signal);
}

InterruptRequest::~InterruptRequest() {
  std::signal(SIGINT, previous_int_ == SIG_ERR ? SIG_DFL : previous_int_);
  std::signal(SIGTERM, previous_term_ == SIG_ERR ? SIG_DFL : previous_term_);
}

bool InterruptRequest::requested() const { return received_signal != 0; }

int InterruptRequest::signal_number() const { return received_signal; }

} // namespace benderlab::cli

#pragma once
// Ctrl-C (SIGINT) and SIGTERM as a request to stop a long run cleanly (write a snapshot, then exit)
// instead of killing it. The first signal only sets a flag that the run polls; the handler then
// steps aside, so a second Ctrl-C kills the program as usual.
namespace benderlab::cli {

class InterruptRequest {
public:
  InterruptRequest();  // installs the handlers
  ~InterruptRequest(); // puts the previous ones back
  InterruptRequest(const InterruptRequest&) = delete;
  InterruptRequest& operator=(const InterruptRequest&) = delete;

  bool requested() const;
  int signal_number() const; // the signal that asked, 0 when none did

private:
  using Handler = void (*)(int);
  Handler previous_int_;
  Handler previous_term_;
};

} // namespace benderlab::cli

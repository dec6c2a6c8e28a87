#include "benderlab/signal/pick.hpp"

namespace benderlab::signal {

ShotView shot_view(const Trace& trace, std::string_view input_channel,
                   std::string_view output_channel) {
  return {trace.channel(input_channel).values, trace.channel(output_channel).values, trace.t0(),
          trace.dt(), trace.source().trigger_time_s.value_or(0.0)};
}

} // namespace benderlab::signal

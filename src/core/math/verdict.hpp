// What a certificate concludes about its claim (every point of an interval is within a limit),
// and what a best-first bisection stops on. Here, below the certificates, as the bisection
// that decides it is plain math.
#pragma once

namespace heptaplan {

enum class Verdict {
  proven,     // the claim holds on the whole interval
  violated,   // it provably fails at some point (the certificate's witness)
  undecided,  // neither could be shown within the limits: treat as not proven
};

}  // namespace heptaplan

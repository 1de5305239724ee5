#include "symbolic/reproducible.h"

#include <cstdlib>

#if defined(__linux__)
#include <sys/personality.h>
#include <unistd.h>
#endif

namespace secular {

void reexec_for_reproducible_order(char** argv) {
#if defined(__linux__)
    if (std::getenv("SECULAR_KEEP_ASLR") != nullptr) return;
    const int current = personality(0xffffffff);
    if (current == -1 || (current & ADDR_NO_RANDOMIZE) != 0) return;  // unknown, or already off
    if (personality(static_cast<unsigned long>(current) | ADDR_NO_RANDOMIZE) == -1) return;
    if ((personality(0xffffffff) & ADDR_NO_RANDOMIZE) == 0) return;  // refused silently
    execv("/proc/self/exe", argv);
    // execv failed: carry on in this process (the order may vary, nothing else changes).
    personality(static_cast<unsigned long>(current));
#else
    (void)argv;
#endif
}

}  // namespace secular

// Reproducible output from run to run.
//
// GiNaC 1.8 (Debian's) seeds the hash of each class with the address of its type name
// (ginac/hash_seed.h, unless built with GINAC_HASH_USE_MANGLED_NAME), and orders the terms
// of sums and products by hash: with address-space randomisation, the same derivation prints
// its terms in a different order on each run (`secular derive` twice gives two texts, the
// generated code differs in its last bits). Executables call this first thing in main: it
// re-executes the process once with randomisation off (Linux personality ADDR_NO_RANDOMIZE),
// so that the order, and everything printed, is the same on every run. Where that is not
// possible (not Linux, a sandbox that forbids it, SECULAR_KEEP_ASLR set) it does nothing.
#pragma once

namespace secular {

void reexec_for_reproducible_order(char** argv);

}  // namespace secular

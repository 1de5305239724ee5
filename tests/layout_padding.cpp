// Linked first into secular_layout_probe (cli/CMakeLists.txt): code and read-only data ahead of
// the program's own, of sizes that are no multiple of a page or of an alignment, so that every
// function and constant of the probe sits at another address than in `secular`. GiNaC seeds the
// hashes that order its sums with such addresses (the type name of realsymbol is one of the
// executable's); what the two programs print must be the same all the same.
__asm__(".pushsection .text\n"
        ".globl secular_layout_padding_code\n"
        "secular_layout_padding_code:\n"
        ".skip 5003, 0x90\n"
        "ret\n"
        ".popsection\n"
        ".pushsection .rodata\n"
        ".globl secular_layout_padding_data\n"
        "secular_layout_padding_data:\n"
        ".skip 12347, 0x5a\n"
        ".popsection\n");

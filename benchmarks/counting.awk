# Reads a qemu `-singlestep -d exec,nochain` log (one "Trace ..." line per
# executed guest instruction; field 5 is the symbol of its address, empty
# outside the program's own symbols) and prints "INSTRUCTIONS ENTRIES": the
# lines from each entry into the function named by -v step=SYMBOL until
# control is back in main, and how many entries there were.
# Used by benchmarks/arm_instructions.sh.
$1 == "Trace" {
  if (!inside) {
    if ($5 == step) { inside = 1; entries++ }
  } else if ($5 == "main") {
    inside = 0
  }
  if (inside) count++
}
END { printf "%d %d\n", count, entries }

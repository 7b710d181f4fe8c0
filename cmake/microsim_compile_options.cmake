# Compile options shared by every MicroSim target.
#
# Warnings are private to each target (never leak into consumers). Release builds
# target a fixed instruction set and forbid FMA contraction so that a recording
# replays to bit-identical numbers on every workstation of a programme:
# -march=native would let two machines round differently.

set(MICROSIM_ISA "x86-64-v3" CACHE STRING "Instruction set for all builds (-march); fixed so replays are bit-identical across workstations")

function(microsim_target_defaults target)
    target_compile_options(${target} PRIVATE
        -Wall -Wextra -pedantic
        -ffp-contract=off
        $<$<BOOL:${MICROSIM_ISA}>:-march=${MICROSIM_ISA}>)
endfunction()

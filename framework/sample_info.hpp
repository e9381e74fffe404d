// One line of the sample registry (samples/registry.cmake), compiled into each sample.
#pragma once

namespace lit {

struct SampleInfo {
    const char* id;    // "01_unlit"
    const char* title; // "Without Lighting or Color"
    const char* slide; // the lecture slide(s) it comes from
};

// The registry line of the sample being built, defined in a file lit_sample()
// (cmake/LitSample.cmake) writes for each sample's executable; it includes nothing else, so it
// compiles in no time.
extern const SampleInfo kThisSample;

} // namespace lit

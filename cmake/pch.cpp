// The translation unit that builds the precompiled umbrella header (see LUMBRICUS_PCH).

// Placeholder so the library target exists; delete when the first real source lands.

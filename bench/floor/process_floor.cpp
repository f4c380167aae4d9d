// The process floor for bench_process: a program that does nothing, linked
// with the objects and the shared libraries of the yieldtrack program, so
// that its start-up cost (loading, relocation, static initialisers) is what
// any command pays before it does any work.
int main() { return 0; }

// The process floor for bench_process: a program that does nothing, linked
// like the yieldtrack program (same libraries), so that its start-up cost is
// what any command pays before it does any work.
int main() { return 0; }

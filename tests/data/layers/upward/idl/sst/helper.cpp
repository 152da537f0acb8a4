// hand-written code under idl/
int x;

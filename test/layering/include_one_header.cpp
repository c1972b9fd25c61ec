// A source of some layer that includes one header, FOON_LAYERING_HEADER (a
// compile definition): test/layering/check_layer_include.cmake compiles it
// with a layer's include directories to check which headers that layer sees.
#include FOON_LAYERING_HEADER

int main() { return 0; }

// q3map2: the command line into a stage (commands/q3map2_main.cpp).
#include "q3map2_main.h"

int main(int argc, char** argv) { return q3::q3map2Main(std::vector<std::string>(argv + 1, argv + argc)); }

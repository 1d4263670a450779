#include "app/cli.hpp"

int main(int argc, char** argv) { return freeflight::app::main(argc, argv); }

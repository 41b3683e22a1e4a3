#include "apps/run.hpp"

int main(int argc, char** argv) { return dem::apps::run<2>(argc, argv); }

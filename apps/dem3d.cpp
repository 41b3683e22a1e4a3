#include "apps/run.hpp"

int main(int argc, char** argv) { return dem::apps::run<3>(argc, argv); }

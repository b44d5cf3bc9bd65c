# Benchmarks are scripts (bench/*.sh) driving wsistack-cli; C++ micro-benchmarks go here.

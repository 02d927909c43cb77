# The kernel depends on GLM only: its exact predicates are its own (predicates.h).
coons_module(kernel PUBLIC_DEPS glm::glm)
# Error-free transformations (TwoSum) must be evaluated as written: no contraction into FMA.
set_source_files_properties(src/predicates.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

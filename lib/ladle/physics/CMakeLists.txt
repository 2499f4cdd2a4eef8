# SPDX-License-Identifier: MIT
# physics: header-only terms of the seed paper's equations.
ladle_module(physics DEPS core neighbors)

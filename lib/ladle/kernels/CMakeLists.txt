# SPDX-License-Identifier: MIT
# kernels: header-only smoothing kernels.
ladle_module(kernels DEPS core)

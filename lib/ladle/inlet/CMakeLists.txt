# SPDX-License-Identifier: MIT
ladle_module(inlet SOURCES gate_inlet.cpp DEPS core neighbors particles physics boundary)

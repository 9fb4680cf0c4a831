//! glsl-run-shadertest

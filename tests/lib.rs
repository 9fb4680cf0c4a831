//! Shared helpers for the integration tests (see the files in this folder).

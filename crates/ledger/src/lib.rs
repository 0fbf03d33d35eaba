//! ledger (skeleton)

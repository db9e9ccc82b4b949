//! (being migrated)

//! Photon mapping, §2.7.

//! Frequency response (paper Figure 3). To be written.

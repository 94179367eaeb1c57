#!/usr/bin/python3
"""Figure 18: reflected spectra |R(w)|/|I(w)| over the fit band, with the DDT fit at K_R."""
import ddt_spectra

if __name__ == "__main__":
    ddt_spectra.main("R", __doc__)

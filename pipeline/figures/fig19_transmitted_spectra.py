#!/usr/bin/python3
"""Figure 19: transmitted spectra |T(w)|/|I(w)| over the fit band, with the DDT fit at K_T."""
import ddt_spectra

if __name__ == "__main__":
    ddt_spectra.main("T", __doc__)

{"pm.vbat", "V", "Battery voltage as measured, unfiltered"},

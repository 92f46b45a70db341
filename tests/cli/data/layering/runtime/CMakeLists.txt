# Declares low as using high, which the table does not say.
runtime_module(low USES high)
runtime_module(high USES low LIBS somelib)

add_library(tramp_reports INTERFACE)

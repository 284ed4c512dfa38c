# crater_io arrives with its issue

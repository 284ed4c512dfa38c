# crater_analysis arrives with its issue

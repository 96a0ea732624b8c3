"""The page ``itr web`` serves (``app_index.html``): data only, a package so that it is installed."""

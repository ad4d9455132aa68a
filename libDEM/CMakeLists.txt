# filled by the core issue

namespace agrimap::eval {}

# rtl

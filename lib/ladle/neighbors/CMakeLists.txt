# sources of ladle/neighbors are added here

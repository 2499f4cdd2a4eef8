# sources of ladle/integrate are added here
